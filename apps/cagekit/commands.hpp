// SPDX-License-Identifier: GPL-3.0-or-later
// Registration of the cagekit subcommands; one source file per subcommand (cmd_*.cpp).
#pragma once

#include <CLI/CLI.hpp>

namespace cagekit::cli {

void add_info_command(CLI::App& app);  // cmd_info.cpp
void add_query_command(CLI::App& app);  // cmd_query.cpp
void add_two_finger_command(CLI::App& app);  // cmd_two_finger.cpp
void add_render_command(CLI::App& app);  // cmd_render.cpp
void add_check_command(CLI::App& app);  // cmd_check.cpp
void add_canonical_command(CLI::App& app);  // cmd_canonical.cpp
void add_free_space_command(CLI::App& app);  // cmd_free_space.cpp
void add_grasps_command(CLI::App& app);  // cmd_grasps.cpp
void add_caging_set_command(CLI::App& app);  // cmd_caging_set.cpp
void add_preprocess_command(CLI::App& app);  // cmd_preprocess.cpp
void add_escaping_distance_command(CLI::App& app);  // cmd_escaping_distance.cpp

}  // namespace cagekit::cli
