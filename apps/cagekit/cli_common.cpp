// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_common.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/free_space.hpp"

namespace cagekit::cli {

int& exit_code_slot() {
  static int code = kExitOk;
  return code;
}

Exact parse_radius(double r, const char* option) {
  if (!std::isfinite(r) || r < 0)
    throw InputError(InputErrorCode::bad_parameter,
                     std::string(option) + " must be a finite number >= 0");
  // Far frames, offsets and search boxes are built a few radii out in doubles: beyond this they
  // would overflow (docs/numeric-model.md).
  if (r > 1e100)
    throw InputError(InputErrorCode::unsupported, std::string(option) + " must be at most 1e100");
  const Exact e = to_exact(r);
  return e * e;
}

std::optional<BatchLine> parse_batch_line(const std::string& line, const Polygon& polygon,
                                          const Exact& r_squared) {
  std::size_t i = 0;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
  if (i == line.size() || line[i] == '#') return std::nullopt;
  BatchLine out;
  std::vector<double> values;
  std::istringstream ss(line);
  std::string tok;
  while (ss >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0') {
      out.invalid = "not a number: '" + tok + "'";
      return out;
    }
    if (!std::isfinite(v)) {
      out.invalid = "non-finite coordinate '" + tok + "'";
      return out;
    }
    values.push_back(v);
  }
  if (values.size() != 4 && values.size() != 6) {
    out.invalid = "wrong number of values: expected 4 (two fingers) or 6 (three fingers), got " +
                  std::to_string(values.size());
    return out;
  }
  for (std::size_t k = 0; k + 1 < values.size(); k += 2) out.fingers.push_back({values[k], values[k + 1]});
  static const char* names[] = {"a", "b", "c"};
  for (std::size_t k = 0; k < out.fingers.size(); ++k) {
    if (!polygon.admits_disk(out.fingers[k], r_squared)) {
      out.invalid = std::string("finger ") + names[k] + " penetrates the polygon";
      out.fingers.clear();
      return out;
    }
  }
  return out;
}

int run_batch(std::istream& in, std::ostream& out, const Polygon& polygon, const Exact& r_squared,
              bool json, const std::function<Verdict(const std::vector<Point2>&)>& decide) {
  int code = kExitOk;
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    auto parsed = parse_batch_line(line, polygon, r_squared);
    if (!parsed) continue;
    Verdict v;
    if (!parsed->invalid.empty()) {
      v.verdict = "invalid";
      v.detail["reason"] = parsed->invalid;
    } else {
      try {
        v = decide(parsed->fingers);
      } catch (const InputError& e) {
        v.verdict = "invalid";
        v.detail = nlohmann::json::object();
        v.detail["reason"] = e.what();
      }
    }
    if (v.verdict == "invalid") code = kExitBadInput;
    if (json) {
      nlohmann::json j = v.detail;
      j["verdict"] = v.verdict;
      j["line"] = lineno;
      out << j.dump() << "\n";
    } else if (v.verdict == "invalid") {
      out << "invalid: " << v.detail.value("reason", std::string("invalid arrangement")) << "\n";
    } else {
      out << v.verdict << "\n";
    }
    out.flush();
  }
  return code;
}

void add_free_space_pockets(render::Scene& scene, const Polygon& polygon, double radius) {
  if (!(radius > 0)) return;
  const FreeSpace fs = FreeSpace::build(polygon, radius);
  if (fs.pocket_count() == 0) return;
  const auto polylines = fs.boundary_polylines(1e-3 * polygon.bbox().diagonal());
  const auto& cycles = fs.cycles();
  for (std::size_t i = 0; i < polylines.size() && i < cycles.size(); ++i)
    if (!cycles[i].outer()) scene.pockets.push_back(polylines[i]);
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << text) || !out.flush())
    throw InputError(InputErrorCode::bad_parameter, "cannot write '" + path + "'");
}

bool stderr_is_terminal() { return ::isatty(2) == 1; }

void set_example(CLI::App* sub, const std::string& example) { sub->footer("Example:\n  " + example); }

}  // namespace cagekit::cli
