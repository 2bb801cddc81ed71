// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers of the test_hunt_*.cpp tests (no tests here); see test_hunt_util.hpp.
#include "test_hunt_util.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "support/test_support.hpp"

namespace cagekit::hunt {

std::vector<Shape> hunt_shapes() {
  return {
      {"T", {{0, 0}, {6, 0}, {6, 1}, {3.5, 1}, {3.5, 5}, {2.5, 5}, {2.5, 1}, {0, 1}}},
      {"E", {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {1, 3}, {1, 4}, {4, 4}, {4, 5}, {0, 5}}},
      {"S", {{0, 0}, {4, 0}, {4, 3}, {1, 3}, {1, 4}, {4, 4}, {4, 5}, {0, 5}, {0, 2}, {3, 2}, {3, 1}, {0, 1}}},
      {"star5",
       {{0, 3}, {0.75, 1}, {3, 1}, {1.25, -0.25}, {2, -2.5}, {0, -1}, {-2, -2.5}, {-1.25, -0.25}, {-3, 1}, {-0.75, 1}}},
      {"arrow", {{0, 0}, {4, 2}, {0, 4}, {1, 2}}},
      {"dumbbell", {{0, 0}, {3, 0}, {3, 1}, {5, 1}, {5, 0}, {8, 0}, {8, 3}, {5, 3}, {5, 2}, {3, 2}, {3, 3}, {0, 3}}},
      {"bowl", {{0, 0}, {6, 0}, {6, 3}, {5, 3}, {4, 1}, {2, 1}, {1, 3}, {0, 3}}},
      {"octagon", {{1, 0}, {2, 0}, {3, 1}, {3, 2}, {2, 3}, {1, 3}, {0, 2}, {0, 1}}},
      {"hexagon", {{2, 0}, {4, 1}, {4, 3}, {2, 4}, {0, 3}, {0, 1}}},
      {"plus", {{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}}},
      {"triangle", {{0, 0}, {4, 0}, {0, 3}}},
      {"hourglass", {{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}}},
      {"C", {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 5}, {5, 5}, {5, 1}, {1, 1}, {1, 5}, {2, 5}, {2, 6}, {0, 6}}},
      {"flask",
       {{0, 0}, {12, 0}, {12, 10}, {6.5, 10}, {6.5, 9}, {11, 9}, {11, 1}, {1, 1}, {1, 9}, {5.5, 9}, {5.5, 10}, {0, 10}}},
      {"U", {{0, 0}, {6, 0}, {6, 5}, {5, 5}, {5, 1}, {1, 1}, {1, 5}, {0, 5}}},
  };
}

Shape hunt_shape(const std::string& name) {
  for (auto& s : hunt_shapes())
    if (s.name == name) return s;
  throw std::logic_error("no hunt shape " + name);
}

namespace {
std::string coords(const std::vector<Point2>& v, const char* open, const char* sep, const char* close,
                   const char* between, bool closing) {
  std::string s;
  const std::size_t n = v.size() + (closing ? 1 : 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& p = v[i % v.size()];
    if (i) s += between;
    s += open + fmt(p.x) + sep + fmt(p.y) + close;
  }
  return s;
}
}  // namespace

std::string write_json(const std::vector<Point2>& v, const std::string& tag) {
  return test::temp_file("{\"vertices\": [" + coords(v, "[", ", ", "]", ", ", false) + "]}", "-" + tag + ".json");
}

std::string write_wkt(const std::vector<Point2>& v) {
  return test::temp_file("POLYGON ((" + coords(v, "", " ", "", ", ", true) + "))", ".wkt");
}

std::string write_geojson_feature(const std::vector<Point2>& v) {
  return test::temp_file(R"({"type": "Feature", "properties": {"name": "hunt"}, "geometry": {"type": "Polygon", "coordinates": [[)" +
                             coords(v, "[", ", ", "]", ", ", true) + "]]}}",
                         ".geojson");
}

std::vector<Point2> candidates(const Polygon& p, std::mt19937_64& rng) {
  std::vector<Point2> out;
  const auto& v = p.vertices();  // CCW
  const std::size_t n = v.size();
  auto snap = [](double x) { return std::ldexp(std::nearbyint(std::ldexp(x, 10)), -10); };
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = v[i], b = v[(i + 1) % n];
    out.push_back(a);
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    for (double t : {0.25, 0.5, 0.75}) {
      const Point2 e{a.x + t * dx, a.y + t * dy};
      out.push_back(e);
      for (double off : {1.0 / 64, 1.0 / 8})  // outward normal of a CCW edge: (dy, -dx)
        out.push_back({snap(e.x + off * dy / len), snap(e.y - off * dx / len)});
    }
  }
  const auto& bb = p.bbox();
  const double w = bb.xmax - bb.xmin, h = bb.ymax - bb.ymin;
  std::uniform_int_distribution<int> u(0, 64);
  for (int k = 0; k < 60; ++k)
    out.push_back({snap(bb.xmin - w / 4 + u(rng) * 1.5 * w / 64), snap(bb.ymin - h / 4 + u(rng) * 1.5 * h / 64)});
  std::vector<Point2> ok;
  for (const auto& q : out)
    if (p.locate(q) >= 0) ok.push_back(q);
  return ok;
}

std::string line_of(const std::vector<Point2>& f) {
  std::string s;
  for (const auto& q : f) s += (s.empty() ? "" : " ") + fmt(q.x) + " " + fmt(q.y);
  return s;
}

std::vector<Point2> parse_line(const std::string& l) {
  std::istringstream is(l);
  std::vector<double> d;
  for (double x; is >> x;) d.push_back(x);
  std::vector<Point2> f;
  for (std::size_t i = 0; i + 1 < d.size(); i += 2) f.push_back({d[i], d[i + 1]});
  return f;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

Batch run_lines(const std::string& cmd, const std::string& file, const std::vector<std::string>& args,
                const std::vector<std::string>& lines) {
  std::vector<std::string> a = {cmd, file};
  a.insert(a.end(), args.begin(), args.end());
  std::string in;
  for (const auto& l : lines) in += l + "\n";
  const auto r = test::run_cli(a, in);
  return {r.exit_code, split_lines(r.out), r.err};
}

}  // namespace cagekit::hunt
