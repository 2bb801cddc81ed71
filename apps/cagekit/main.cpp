// SPDX-License-Identifier: GPL-3.0-or-later
// cagekit: exact caging grasps of planar polygons (command line; contract in
// ../shared/reference/cli-contract.md, documented in docs/cli.md).
#include <exception>
#include <iostream>

#include "cagekit/geometry/errors.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  using namespace cagekit;
  CLI::App app{"cagekit: exact caging grasps of planar polygons with two and three fingers"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "cagekit 0.1.0");
  cli::add_info_command(app);
  cli::add_query_command(app);
  cli::add_two_finger_command(app);
  cli::add_render_command(app);
  cli::add_check_command(app);
  cli::add_canonical_command(app);
  cli::add_free_space_command(app);
  cli::add_grasps_command(app);
  cli::add_caging_set_command(app);
  cli::add_preprocess_command(app);
  cli::add_escaping_distance_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input: one "error:" line and exit code 2 (CLI contract).
    std::cerr << "error: " << e.what() << " (see --help)\n";
    return cli::kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: internal: " << e.what() << "\n";
    return cli::kExitInternal;
  }
  return cli::exit_code_slot();
}
