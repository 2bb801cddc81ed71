// SPDX-License-Identifier: GPL-3.0-or-later
#include "support/test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cagekit/geometry/polygon_io.hpp"

namespace cagekit::test {

std::string shapes_dir() { return CAGEKIT_SHAPES_DIR; }

std::vector<std::string> shape_files(const std::string& sub, std::size_t nmin, std::size_t nmax) {
  std::vector<std::string> out;
  std::ifstream idx(shapes_dir() + "/" + sub + "/index.tsv");
  std::string line;
  std::getline(idx, line);  // header
  while (std::getline(idx, line)) {
    std::istringstream ss(line);
    std::string name, n;
    std::getline(ss, name, '\t');
    std::getline(ss, n, '\t');
    const std::size_t nv = std::stoul(n);
    if (nv >= nmin && nv <= nmax) out.push_back(name + ".json");
  }
  std::sort(out.begin(), out.end());
  return out;
}

Polygon load_shape(const std::string& sub, const std::string& file) {
  return read_polygon(shapes_dir() + "/" + sub + "/" + file);
}

Polygon random_star_polygon(std::mt19937_64& rng, std::size_t n, double rmin, double rmax) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    std::vector<double> ang(n);
    for (auto& a : ang) a = u(rng) * 2 * M_PI;
    std::sort(ang.begin(), ang.end());
    std::vector<Point2> v;
    for (double a : ang) {
      const double r = rmin + (rmax - rmin) * u(rng);
      // Round to a 1e-6 grid like the shared shapes.
      v.push_back({std::round(r * std::cos(a) * 1e6) / 1e6, std::round(r * std::sin(a) * 1e6) / 1e6});
    }
    try {
      return Polygon::from_vertices(v);
    } catch (...) {
      // Rare: duplicate angles or rounding made it non-simple; draw again.
    }
  }
}

Point2 star_ray_point(const Polygon& P, double phi, double out) {
  const double ux = std::cos(phi), uy = std::sin(phi);
  double best = 0;
  for (std::size_t e = 0; e < P.size(); ++e) {
    const Point2 a = P.vertex(e), b = P.vertex(e + 1);
    // Solve s u = a + r (b − a).
    const double ex = b.x - a.x, ey = b.y - a.y, det = ux * (-ey) - uy * (-ex);
    if (det == 0) continue;
    const double s = (a.x * (-ey) - a.y * (-ex)) / det, r = (ux * a.y - uy * a.x) / det;
    if (r >= 0 && r <= 1 && s > best) best = s;
  }
  return {(best + out) * ux, (best + out) * uy};
}

Polygon random_convex_polygon(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double ax = 0.6 + 0.8 * u(rng), by = 0.6 + 0.8 * u(rng);
  for (;;) {
    std::vector<double> ang(n);
    for (auto& a : ang) a = u(rng) * 2 * M_PI;
    std::sort(ang.begin(), ang.end());
    std::vector<Point2> v;
    for (double a : ang) v.push_back({std::round(ax * std::cos(a) * 1e6) / 1e6, std::round(by * std::sin(a) * 1e6) / 1e6});
    try {
      Polygon p = Polygon::from_vertices(v);
      if (p.is_convex() && p.size() == n) return p;
    } catch (...) {
    }
  }
}

std::uint64_t test_seed(std::uint64_t fallback) {
  std::uint64_t s = fallback;
  if (const char* e = std::getenv("CAGEKIT_SEED")) s = std::strtoull(e, nullptr, 10);
  std::cerr << "[seed] CAGEKIT_SEED=" << s << "\n";
  return s;
}

std::string temp_file(const std::string& contents, const std::string& suffix) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / ("cagekit_test_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(counter++) + suffix)).string();
  std::ofstream(path) << contents;
  return path;
}

CliResult run_cli(const std::vector<std::string>& args, const std::string& stdin_text) {
  const std::string in = temp_file(stdin_text, ".in");
  const std::string out = temp_file("", ".out");
  const std::string err = temp_file("", ".err");
  std::string cmd = std::string("'") + CAGEKIT_CLI + "'";
  for (const auto& a : args) {
    std::string q;
    for (char c : a) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    cmd += " '" + q + "'";
  }
  cmd += " <'" + in + "' >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::ostringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace cagekit::test
