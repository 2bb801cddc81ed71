// SPDX-License-Identifier: GPL-3.0-or-later
#include "three_finger_xval.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>

#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "crossval_util.hpp"
#include "support/test_support.hpp"

namespace cagekit::crossval::xval3 {

namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string shell_quote(const std::string& a) {
  std::string q = "'";
  for (char c : a) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string l;
  while (std::getline(is, l)) out.push_back(l);
  return out;
}

std::string first_line(const std::string& s) {
  const auto p = s.find('\n');
  return p == std::string::npos ? s : s.substr(0, p);
}

bool decided(const std::string& v) { return v == "caging" || v == "not-caging"; }


Polygon snapped_polygon(const Polygon& p) {
  const double u = snap_unit(p);
  std::vector<Point2> v;
  for (const auto& q : p.vertices()) {
    const Point2 s = snap(q, u);
    if (v.empty() || v.back() != s) v.push_back(s);
  }
  while (v.size() > 1 && v.front() == v.back()) v.pop_back();
  return Polygon::from_vertices(v);
}

Point2 lerp(const Point2& a, const Point2& b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; }

// Point at perimeter fraction f in [0, 1) of P (edge index and parameter).
std::pair<std::size_t, double> at_perimeter(const Polygon& p, double f) {
  double total = 0;
  std::vector<double> len;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2 a = p.vertex(i), b = p.vertex(i + 1);
    len.push_back(std::hypot(b.x - a.x, b.y - a.y));
    total += len.back();
  }
  f = f - std::floor(f);
  double acc = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (acc + len[i] >= f * total) return {i, std::clamp((f * total - acc) / len[i], 0.0, 1.0)};
    acc += len[i];
  }
  return {p.size() - 1, 0.5};
}

// A point near the boundary at perimeter fraction f, pushed out along the outward normal of
// its edge by `push` (0: exactly on the edge, using the exact midpoint). nullopt if not
// admissible for radius r.
std::optional<Point2> near_boundary(const Polygon& p, double f, double push, double r) {
  auto [i, t] = at_perimeter(p, f);
  const Point2 a = p.vertex(i), b = p.vertex(i + 1);
  const double u = snap_unit(p);
  Point2 q = push == 0 ? Point2{(a.x + b.x) / 2, (a.y + b.y) / 2} : lerp(a, b, t);
  if (push != 0) {
    const double dx = b.x - a.x, dy = b.y - a.y, l = std::hypot(dx, dy);
    q = snap({q.x + dy / l * push, q.y - dx / l * push}, u);  // CCW: outward normal (dy, -dx)
  }
  if (!p.admits_disk(q, Exact(r) * Exact(r))) return std::nullopt;
  return q;
}

struct Transform {
  std::string name;
  std::function<Point2(const Point2&)> map;
  bool exact;
};

std::vector<Transform> transforms(const Polygon& p) {
  const double e = std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(p.bbox().diagonal()))));
  const double t1 = 1.5 * 2 * e, t2 = -1.25 * e;
  const double c = std::cos(0.6), s = std::sin(0.6);
  return {
      {"rot90", [](const Point2& q) { return Point2{-q.y, q.x}; }, true},
      {"rot180", [](const Point2& q) { return Point2{-q.x, -q.y}; }, true},
      {"mirror-x", [](const Point2& q) { return Point2{-q.x, q.y}; }, true},
      {"swap-xy", [](const Point2& q) { return Point2{q.y, q.x}; }, true},
      {"scale-2^-7", [](const Point2& q) { return Point2{std::ldexp(q.x, -7), std::ldexp(q.y, -7)}; }, true},
      {"scale-2^9", [](const Point2& q) { return Point2{std::ldexp(q.x, 9), std::ldexp(q.y, 9)}; }, true},
      {"translate", [=](const Point2& q) { return Point2{q.x + t1, q.y + t2}; }, true},
      {"rot90-scale3-translate", [=](const Point2& q) { return Point2{-3 * q.y + t2, 3 * q.x + t1}; }, true},
      {"rot0.6(inexact)", [=](const Point2& q) { return Point2{c * q.x - s * q.y, s * q.x + c * q.y}; }, false},
  };
}

std::vector<std::vector<int>> permutations(std::size_t fingers) {
  if (fingers == 2) return {{1, 0}};
  return {{1, 0, 2}, {0, 2, 1}, {2, 1, 0}, {1, 2, 0}, {2, 0, 1}};
}

std::string sanitize(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return s;
}

}  // namespace

double snap_unit(const Polygon& p) {
  return std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(p.bbox().diagonal()))) - 26);
}

Point2 snap(const Point2& q, double unit) { return {std::round(q.x / unit) * unit, std::round(q.y / unit) * unit}; }

std::string coords(const std::vector<Point2>& fingers) {
  std::string s;
  for (const auto& f : fingers) s += (s.empty() ? "" : " ") + num(f.x) + " " + num(f.y);
  return s;
}

std::string write_polygon(const std::vector<Point2>& v, const std::string& path) {
  std::ofstream f(path);
  f << "{\"vertices\": [";
  for (std::size_t i = 0; i < v.size(); ++i) f << (i ? ", " : "") << "[" << num(v[i].x) << ", " << num(v[i].y) << "]";
  f << "]}\n";
  return path;
}

bool query_has_budget(const std::string& cli) {
  const std::string tmp = test::temp_file("", ".help");
  std::system((shell_quote(cli) + " query --help >" + shell_quote(tmp) + " 2>&1").c_str());
  const bool has = slurp(tmp).find("--budget") != std::string::npos;
  std::filesystem::remove(tmp);
  return has;
}

CliRun run_cli(const std::string& cli, const std::vector<std::string>& args, const std::string& stdin_text) {
  const std::string in = test::temp_file(stdin_text, ".in"), o = test::temp_file("", ".out"), e = test::temp_file("", ".err");
  std::string cmd = shell_quote(cli);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " <" + shell_quote(in) + " >" + shell_quote(o) + " 2>" + shell_quote(e);
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = slurp(o);
  r.err = slurp(e);
  std::filesystem::remove(in);
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return r;
}

std::vector<std::string> run_batch(const std::string& cli, const std::string& cmd, const std::string& polygon_file,
                                   const std::vector<std::string>& args, const std::vector<std::string>& lines,
                                   std::vector<int>* exit_codes, double* seconds) {
  std::vector<std::string> out;
  const std::string in = test::temp_file("", ".in"), o = test::temp_file("", ".out"), e = test::temp_file("", ".err");
  std::string base = shell_quote(cli) + " " + cmd + " " + shell_quote(polygon_file);
  for (const auto& a : args) base += " " + shell_quote(a);
  base += " <" + shell_quote(in) + " >" + shell_quote(o) + " 2>" + shell_quote(e);
  std::size_t start = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (start < lines.size()) {
    {
      std::ofstream f(in);
      for (std::size_t i = start; i < lines.size(); ++i) f << lines[i] << "\n";
    }
    const int status = std::system(base.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    if (exit_codes) exit_codes->push_back(code);
    auto got = split_lines(slurp(o));
    const std::size_t want = lines.size() - start;
    if (got.size() > want) got.resize(want);
    for (auto& g : got) out.push_back(g);
    start += got.size();
    if (start >= lines.size()) break;
    const std::string msg = "error: exit " + std::to_string(code) + ": " + first_line(slurp(e));
    if (got.empty() && code == 2) {  // the whole run was refused (bad polygon, unsupported option)
      while (start < lines.size()) out.push_back(msg), ++start;
      break;
    }
    out.push_back(msg);  // the line that stopped the run
    ++start;
  }
  if (seconds) *seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::filesystem::remove(in);
  std::filesystem::remove(o);
  std::filesystem::remove(e);
  return out;
}

std::string Report::summary() const {
  std::ostringstream os;
  os << "[xval3] scenes " << scenes << " (skipped " << scenes_skipped << "), placements " << placements
     << ": query decided " << query_decided << " (caging " << query_caging << "), query errors " << query_errors
     << "; check decided " << check_decided << ", unknown " << check_unknown << "; compared " << compared
     << ", disagreements " << disagreements << "\n"
     << "[xval3] row changes " << bisections_started << ", bisected to the tolerance " << bisections << ": sides (at the tolerance and at 1e-2) compared " << bisection_sides_compared << ", disagreements "
     << bisection_disagreements << "; invariance (exact transforms + permutations) compared " << invariance_compared
     << ", mismatches " << invariance_mismatches << "; inexact rotation compared " << inexact_compared
     << ", mismatches " << inexact_mismatches << "; exit-code anomalies " << exit_code_anomalies << "\n"
     << "[xval3] time: query " << std::lround(seconds_query) << " s, check " << std::lround(seconds_check) << " s";
  return os.str();
}

Report& Report::operator+=(const Report& o) {
  scenes += o.scenes;
  scenes_skipped += o.scenes_skipped;
  placements += o.placements;
  query_decided += o.query_decided;
  query_caging += o.query_caging;
  query_errors += o.query_errors;
  check_decided += o.check_decided;
  check_unknown += o.check_unknown;
  compared += o.compared;
  disagreements += o.disagreements;
  bisections += o.bisections;
  bisections_started += o.bisections_started;
  bisection_sides_compared += o.bisection_sides_compared;
  bisection_disagreements += o.bisection_disagreements;
  invariance_compared += o.invariance_compared;
  invariance_mismatches += o.invariance_mismatches;
  inexact_compared += o.inexact_compared;
  inexact_mismatches += o.inexact_mismatches;
  exit_code_anomalies += o.exit_code_anomalies;
  seconds_query += o.seconds_query;
  seconds_check += o.seconds_check;
  problems.insert(problems.end(), o.problems.begin(), o.problems.end());
  return *this;
}

namespace {

// Base-finger pairs (or single base fingers for two-finger disk scenes) of one kind.
std::optional<std::vector<Point2>> make_base(const Polygon& p, const std::string& kind, double r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double diag = p.bbox().diagonal();
  const double unit = snap_unit(p);
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double f = u(rng);
    std::optional<Point2> a, b;
    if (kind == "close") {
      a = near_boundary(p, f, r + 0.01 * diag, r);
      b = near_boundary(p, f + 0.3 + 0.1 * u(rng), r + 0.01 * diag, r);
    } else if (kind == "touching") {
      a = near_boundary(p, f, 0, r);  // exact edge midpoint
      b = near_boundary(p, f + 0.35 + 0.1 * u(rng), 0.002 * diag, r);
    } else if (kind == "vertices") {
      const std::size_t i = rng() % p.size();
      a = p.vertex(i);
      b = p.vertex(i + std::max<std::size_t>(1, p.size() / 3));
    } else if (kind == "vertex-edge") {
      a = p.vertex(rng() % p.size());
      b = near_boundary(p, f, 0, r);
    } else if (kind == "mixed") {
      a = near_boundary(p, f, r + 0.005 * diag, r);
      b = near_boundary(p, f + 0.4 + 0.1 * u(rng), r + 0.1 * diag, r);
    } else if (kind == "caging-pair") {
      // A base pair that cages P alone (exact two-finger query): every third finger cages.
      const auto q = two_finger::CagingQuery::build(p);
      const auto& bb = p.bbox();
      std::uniform_real_distribution<double> ux(bb.xmin, bb.xmax), uy(bb.ymin, bb.ymax);
      for (int k = 0; k < 20000; ++k) {
        const Point2 x = snap({ux(rng), uy(rng)}, unit), y = snap({ux(rng), uy(rng)}, unit);
        if (p.locate(x) < 0 || p.locate(y) < 0 || x == y) continue;
        if (q.query(x, y).caging) return std::vector<Point2>{x, y};
      }
      return std::nullopt;
    } else if (kind == "single-close") {  // two-finger scene: one base finger
      a = near_boundary(p, f, r + 0.01 * diag, r);
      if (a) return std::vector<Point2>{*a};
      continue;
    }
    if (a && b && *a != *b) return std::vector<Point2>{*a, *b};
  }
  return std::nullopt;
}

Polygon scaled_to(const Polygon& p, double diag) {
  const double k = diag / p.bbox().diagonal();
  std::vector<Point2> v;
  for (const auto& q : p.vertices()) v.push_back({q.x * k, q.y * k});
  return Polygon::from_vertices(v);
}

}  // namespace

std::vector<Scene> make_scenes(std::uint64_t seed, double scale, int disk_scenes) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<std::string, Polygon>> polys;
  auto add = [&](const std::string& name, const Polygon& p) {
    try {
      polys.push_back({name, snapped_polygon(p)});
    } catch (...) {
    }
  };
  add("triangle", Polygon::from_vertices({{0, 0}, {4, 0}, {0, 3}}));
  const int k = std::max(1, static_cast<int>(std::lround(scale)));
  for (int i = 0; i < 2 * k; ++i) add("convex" + std::to_string(5 + 3 * i), test::random_convex_polygon(rng, 5 + 3 * i));
  for (int i = 0; i < 3 * k; ++i) add("star" + std::to_string(7 + 3 * i), test::random_star_polygon(rng, 7 + 3 * i, 0.3, 1.0));
  for (const auto& np : degenerate_polygons())
    if (np.name == "U" || np.name == "C" || np.name == "comb" || np.name == "V-notch" || np.name == "L" ||
        np.name == "cross")
      add(np.name, np.polygon);
  auto glyphs = test::shape_files("glyphs", 6, 30);
  std::shuffle(glyphs.begin(), glyphs.end(), rng);
  int ng = 0, nh = 0;
  for (const auto& g : glyphs) {
    const Polygon p = test::load_shape("glyphs", g);
    const std::string name = std::filesystem::path(g).stem().string();
    if (!p.is_convex() && ng < 4 * k) {
      add(name, p);
      ++ng;
    } else if (nh < 2 * k) {
      const auto h = convex_hull(p.vertices());
      if (h.size() >= 5) {
        add("hull-" + name, Polygon::from_vertices(h));
        ++nh;
      }
    }
    if (ng >= 4 * k && nh >= 2 * k) break;
  }
  add("country-italy_ITA_n50", test::load_shape("countries", "italy_ITA_n50.json"));

  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"close", "vertices"}, {"touching", "caging-pair"}, {"close", "mixed"}, {"vertex-edge", "close"}};
  std::vector<Scene> out;
  for (std::size_t i = 0; i < polys.size(); ++i) {
    const auto& [name, p] = polys[i];
    const auto& [k1, k2] = kinds[i % kinds.size()];
    for (const std::string& kind : {k1, k2}) {
      auto base = make_base(p, kind, 0.0, rng);
      std::string used = kind;
      if (!base) base = make_base(p, used = "close", 0.0, rng);  // e.g. convex P: no caging pair
      if (!base) continue;
      out.push_back({name + "/" + used, p, *base, 0.0, used});
    }
  }
  // Disk fingers (radius 2% of the diagonal): three-finger and two-finger scenes.
  for (int i = 0; i < disk_scenes && !polys.empty(); ++i) {
    const auto& [name, p] = polys[(3 * i + 1) % polys.size()];
    const double r = std::round(0.02 * p.bbox().diagonal() / snap_unit(p)) * snap_unit(p);
    const std::string kind = i % 2 == 0 ? "close" : "single-close";
    if (auto base = make_base(p, kind, r, rng)) out.push_back({name + "/disk-" + kind, p, *base, r, kind});
  }
  return out;
}

std::vector<Scene> fast_scenes() {
  std::vector<Scene> out;
  std::mt19937_64 rng(20261213);
  const Polygon tri = snapped_polygon(Polygon::from_vertices({{0, 0}, {4, 0}, {0, 3}}));
  out.push_back({"triangle/close", tri, {{2, -0.03125}, {-0.03125, 1.5}}, 0.0, "close"});
  // Disk fingers (refused by builds whose query has no disk-finger support: scene skipped).
  out.push_back({"triangle/disk-close", tri, {{2, -0.125}, {-0.125, 1.5}}, 0.0625, "close"});
  out.push_back({"triangle/vertex-edge", tri, {{0, 0}, {2, 1.5}}, 0.0, "vertex-edge"});
  for (const auto& np : degenerate_polygons())
    if (np.name == "V-notch") {
      const Polygon p = snapped_polygon(np.polygon);
      out.push_back({"V-notch/touching", p, {{2, 0}, {4, 1.5}}, 0.0, "touching"});
    } else if (np.name == "H") {  // fingers in the two notches squeeze the bar: caging alone
      const Polygon p = snapped_polygon(np.polygon);
      out.push_back({"H/caging-pair", p, {{5, 8}, {5, 2}}, 0.0, "caging-pair"});
    } else if (np.name == "comb") {
      const Polygon p = snapped_polygon(np.polygon);
      out.push_back({"comb/touching", p, {{4.5, 6}, {9.5, 1}}, 0.0, "touching"});
    }
  const Polygon star = snapped_polygon(test::random_star_polygon(rng, 8, 0.4, 1.0));
  if (auto b = make_base(star, "close", 0.0, rng)) out.push_back({"star8/close", star, *b, 0.0, "close"});
  return out;
}

Report run_scene(const Scene& s, const Options& o, std::ostream& log) {
  Report rep;
  rep.scenes = 1;
  const Polygon& p = s.polygon;
  const double diag = p.bbox().diagonal(), unit = snap_unit(p);
  const Exact r2 = Exact(s.radius) * Exact(s.radius);
  std::filesystem::create_directories(o.out_dir);
  const std::string file = write_polygon(p.vertices(), o.out_dir + "/" + sanitize(s.name) + ".json");
  std::vector<std::string> qargs = {"--radius", num(s.radius)}, cargs = qargs;
  static std::map<std::string, bool> budget_cache;
  if (!budget_cache.count(o.cli)) budget_cache[o.cli] = query_has_budget(o.cli);
  if (budget_cache[o.cli]) qargs.insert(qargs.end(), {"--budget", num(o.query_budget)});
  std::vector<std::string> cgrid = cargs, cbis = cargs;
  cgrid.insert(cgrid.end(), {"--budget", num(o.check_budget)});
  cbis.insert(cbis.end(), {"--budget", num(o.check_bisect_budget)});

  auto repro = [&](const std::string& cmd, const std::string& f, const std::vector<Point2>& fingers) {
    std::string r = "echo '" + coords(fingers) + "' | " + o.cli + " " + cmd + " " + f;
    if (s.radius > 0) r += " --radius " + num(s.radius);
    if (cmd == "check") r += " --budget 20";
    return r;
  };
  auto with_c = [&](const Point2& c) {
    auto f = s.base;
    f.push_back(c);
    return f;
  };

  // 1. Placements: the grid (row-major, inside P skipped) and every vertex and edge midpoint.
  struct Placement {
    Point2 c;
    int i = -1, j = -1;  // grid indices; -1 for boundary placements
  };
  std::vector<Placement> pl;
  const auto& bb = p.bbox();
  const double m = o.margin * std::max(bb.xmax - bb.xmin, bb.ymax - bb.ymin);
  const double x0 = bb.xmin - m, y0 = bb.ymin - m, w = bb.xmax - bb.xmin + 2 * m, h = bb.ymax - bb.ymin + 2 * m;
  std::vector<std::vector<int>> at(o.grid, std::vector<int>(o.grid, -1));
  for (int j = 0; j < o.grid; ++j)
    for (int i = 0; i < o.grid; ++i) {
      const Point2 c = snap({x0 + w * i / (o.grid - 1), y0 + h * j / (o.grid - 1)}, unit);
      if (!p.admits_disk(c, r2)) continue;
      at[i][j] = static_cast<int>(pl.size());
      pl.push_back({c, i, j});
    }
  if (s.radius == 0)
    for (std::size_t v = 0; v < p.size(); ++v) {
      pl.push_back({p.vertex(v)});
      pl.push_back({{(p.vertex(v).x + p.vertex(v + 1).x) / 2, (p.vertex(v).y + p.vertex(v + 1).y) / 2}});
    }
  std::vector<std::string> lines;
  for (const auto& x : pl) lines.push_back(coords(with_c(x.c)));
  rep.placements = pl.size();

  std::vector<int> codes;
  const auto qv = run_batch(o.cli, "query", file, qargs, lines, &codes, &rep.seconds_query);
  std::size_t qerr = 0;
  for (const auto& v : qv) qerr += v.rfind("error", 0) == 0;
  if (qerr == qv.size()) {
    rep.scenes_skipped = 1;
    rep.placements = 0;
    rep.problems.push_back("QUERY-REFUSED " + s.name + ": " + (qv.empty() ? "" : qv[0]) + " | " +
                           repro("query", file, with_c(pl.empty() ? s.base[0] : pl[0].c)));
    if (o.verbose) log << "[xval3] " << s.name << ": query refused every line: " << (qv.empty() ? "" : qv[0]) << "\n";
    return rep;
  }
  for (int c : codes)
    if (c != 0 && c != 1) ++rep.exit_code_anomalies;
  // check on: every boundary placement, every caging one, every grid placement with a
  // 4-neighbour of another query verdict, and the grid points with i, j multiples of
  // check_stride (the certifier is ~50x slower than query: docs/testing.md).
  std::vector<std::size_t> to_check;
  std::vector<std::string> clines;
  for (std::size_t k = 0; k < pl.size(); ++k) {
    bool want = pl[k].i < 0 || qv[k] == "caging" || (pl[k].i % o.check_stride == 0 && pl[k].j % o.check_stride == 0);
    for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int i2 = pl[k].i + di, j2 = pl[k].j + dj;
      if (pl[k].i < 0 || i2 < 0 || j2 < 0 || i2 >= o.grid || j2 >= o.grid || at[i2][j2] < 0) continue;
      want = want || qv[at[i2][j2]] != qv[k];
    }
    if (want) to_check.push_back(k), clines.push_back(lines[k]);
  }
  const auto cv_some = run_batch(o.cli, "check", file, cgrid, clines, nullptr, &rep.seconds_check);
  std::vector<std::string> cv(pl.size(), "not-run");
  for (std::size_t t = 0; t < to_check.size(); ++t) cv[to_check[t]] = cv_some[t];
  for (std::size_t k = 0; k < pl.size(); ++k) {
    const auto& q = qv[k];
    const auto& c = cv[k];
    if (decided(q)) {
      ++rep.query_decided;
      rep.query_caging += q == "caging";
    } else {
      ++rep.query_errors;
      rep.problems.push_back("QUERY-NO-VERDICT " + s.name + " got '" + q + "' | " + repro("query", file, with_c(pl[k].c)));
    }
    if (decided(c))
      ++rep.check_decided;
    else if (c != "not-run")
      ++rep.check_unknown;
    if (decided(q) && decided(c)) {
      ++rep.compared;
      if (q != c) {
        ++rep.disagreements;
        rep.problems.push_back("DISAGREE " + std::string(pl[k].i < 0 ? "boundary" : "grid") + " " + s.name +
                               " query=" + q + " check=" + c + " | " + repro("query", file, with_c(pl[k].c)) +
                               " ; " + repro("check", file, with_c(pl[k].c)));
      }
    }
  }

  // 2. Bisection along rows where query's verdict changes between adjacent admissible points.
  struct Interval {
    Point2 lo, hi;
    std::string vlo, vhi;
    bool alive = true;
    bool coarse = false;   // lo, hi were also recorded below 1e-2 x diagonal (check decides there more often)
    Point2 lo2, hi2;
  };
  std::vector<Interval> iv;
  for (int j = 0; j < o.grid; ++j)
    for (int i = 0; i + 1 < o.grid; ++i) {
      const int a = at[i][j], b = at[i + 1][j];
      if (a < 0 || b < 0 || !decided(qv[a]) || !decided(qv[b]) || qv[a] == qv[b]) continue;
      iv.push_back({pl[a].c, pl[b].c, qv[a], qv[b]});
    }
  rep.bisections_started = iv.size();
  for (int round = 0; round < 40; ++round) {
    std::vector<std::size_t> todo;
    std::vector<std::string> ml;
    std::vector<Point2> mids;
    for (std::size_t k = 0; k < iv.size(); ++k) {
      if (!iv[k].alive || std::abs(iv[k].hi.x - iv[k].lo.x) <= o.bisect_rel * diag) continue;
      const Point2 mid{(iv[k].lo.x + iv[k].hi.x) / 2, iv[k].lo.y};
      if (!p.admits_disk(mid, r2)) {  // the row crosses P between them: not a verdict change in F
        iv[k].alive = false;
        continue;
      }
      todo.push_back(k);
      mids.push_back(mid);
      ml.push_back(coords(with_c(mid)));
    }
    if (todo.empty()) break;
    const auto mv = run_batch(o.cli, "query", file, qargs, ml, nullptr, &rep.seconds_query);
    for (std::size_t t = 0; t < todo.size(); ++t) {
      auto& x = iv[todo[t]];
      if (!decided(mv[t])) {
        ++rep.query_errors;
        rep.problems.push_back("QUERY-NO-VERDICT bisection " + s.name + " got '" + mv[t] + "' | " +
                               repro("query", file, with_c(mids[t])));
        x.alive = false;
      } else if (mv[t] == x.vlo) {
        x.lo = mids[t];
      } else {
        x.hi = mids[t];
      }
      if (!x.coarse && std::abs(x.hi.x - x.lo.x) <= 1e-2 * diag) x.coarse = true, x.lo2 = x.lo, x.hi2 = x.hi;
    }
  }
  std::vector<std::string> bl;
  std::vector<std::pair<std::size_t, int>> bref;
  for (std::size_t k = 0; k < iv.size(); ++k)
    if (iv[k].alive) {
      ++rep.bisections;
      if (!iv[k].coarse) iv[k].lo2 = iv[k].lo, iv[k].hi2 = iv[k].hi;  // the grid step was already below 1e-2
      bl.push_back(coords(with_c(iv[k].lo)));
      bl.push_back(coords(with_c(iv[k].hi)));
      bl.push_back(coords(with_c(iv[k].lo2)));
      bl.push_back(coords(with_c(iv[k].hi2)));
    }
  const auto bc = run_batch(o.cli, "check", file, cbis, bl, nullptr, &rep.seconds_check);
  {
    std::size_t t = 0;
    for (auto& x : iv) {
      if (!x.alive) continue;
      for (int side = 0; side < 4; ++side, ++t) {
        const std::string& qsv = side % 2 ? x.vhi : x.vlo;
        if (!decided(bc[t])) continue;
        ++rep.bisection_sides_compared;
        if (bc[t] != qsv) {
          ++rep.bisection_disagreements;
          const Point2 c = side == 0 ? x.lo : side == 1 ? x.hi : side == 2 ? x.lo2 : x.hi2;
          rep.problems.push_back("DISAGREE bisection " + s.name + " query=" + qsv + " check=" + bc[t] + " | " +
                                 repro("query", file, with_c(c)) + " ; " + repro("check", file, with_c(c)));
        }
      }
    }
  }

  // 3. Invariance: a sample of decided placements, every bisection end point and every boundary
  // placement, under exact similarities, an inexact rotation and permutations of the fingers.
  if (o.invariance) {
    std::vector<std::pair<std::vector<Point2>, std::string>> sample;  // fingers, query verdict
    std::vector<std::size_t> grid_ok;
    for (std::size_t k = 0; k < pl.size(); ++k)
      if (decided(qv[k])) {
        if (pl[k].i < 0)
          sample.push_back({with_c(pl[k].c), qv[k]});
        else
          grid_ok.push_back(k);
      }
    std::mt19937_64 rng(std::hash<std::string>{}(s.name));
    std::shuffle(grid_ok.begin(), grid_ok.end(), rng);
    std::stable_partition(grid_ok.begin(), grid_ok.end(), [&](std::size_t k) { return qv[k] == "caging"; });
    // Half caging (when there are), the rest not-caging.
    std::size_t ncage = std::count_if(grid_ok.begin(), grid_ok.end(), [&](std::size_t k) { return qv[k] == "caging"; });
    const std::size_t want = o.invariance_samples;
    const std::size_t take_c = std::min(ncage, want / 2);
    for (std::size_t k = 0; k < take_c; ++k) sample.push_back({with_c(pl[grid_ok[k]].c), qv[grid_ok[k]]});
    for (std::size_t k = ncage; k < grid_ok.size() && k - ncage < want - take_c; ++k)
      sample.push_back({with_c(pl[grid_ok[k]].c), qv[grid_ok[k]]});
    for (const auto& x : iv)
      if (x.alive) {
        sample.push_back({with_c(x.lo), x.vlo});
        sample.push_back({with_c(x.hi), x.vhi});
      }
    auto compare = [&](const std::string& what, const std::string& f2, const std::vector<std::vector<Point2>>& moved,
                       bool exact) {
      std::vector<std::string> ml;
      for (const auto& fs : moved) ml.push_back(coords(fs));
      const auto mv = run_batch(o.cli, "query", f2, qargs, ml, nullptr, &rep.seconds_query);
      for (std::size_t t = 0; t < sample.size(); ++t) {
        if (!exact && !decided(mv[t])) continue;  // rounding may push a touching finger inside
        if (mv[t].rfind("error", 0) == 0) {  // no verdict at all: counted as a query error
          ++rep.query_errors;
          rep.problems.push_back("QUERY-NO-VERDICT " + what + " " + s.name + " got '" + mv[t] + "' | " +
                                 repro("query", f2, moved[t]));
          continue;
        }
        (exact ? rep.invariance_compared : rep.inexact_compared)++;
        if (mv[t] == sample[t].second) continue;
        (exact ? rep.invariance_mismatches : rep.inexact_mismatches)++;
        std::string line = std::string(exact ? "INVARIANCE " : "INEXACT-ROTATION ") + what + " " + s.name +
                           " original=" + sample[t].second + " moved=" + mv[t];
        if (!exact) {  // which side is wrong? ask the certifier on both scenes
          const auto c0 = run_batch(o.cli, "check", file, cbis, {coords(sample[t].first)});
          const auto c1 = run_batch(o.cli, "check", f2, cbis, {ml[t]});
          line += " check(original)=" + c0[0] + " check(moved)=" + c1[0];
        }
        rep.problems.push_back(line + " | " + repro("query", file, sample[t].first) + " ; " + repro("query", f2, moved[t]));
      }
    };
    for (const auto& tr : transforms(p)) {
      std::vector<Point2> v;
      for (const auto& q : p.vertices()) v.push_back(tr.map(q));
      const std::string f2 = write_polygon(v, o.out_dir + "/" + sanitize(s.name) + "-" + sanitize(tr.name) + ".json");
      std::vector<std::vector<Point2>> moved;
      for (const auto& [fs, verdict] : sample) {
        std::vector<Point2> g;
        for (const auto& x : fs) g.push_back(tr.map(x));
        moved.push_back(g);
      }
      // A radius scales with the scene.
      const auto saved = qargs;
      const double k = std::hypot(tr.map({1, 0}).x - tr.map({0, 0}).x, tr.map({1, 0}).y - tr.map({0, 0}).y);
      if (s.radius > 0) qargs[1] = num(s.radius * k);
      compare(tr.name, f2, moved, tr.exact);  // r is dyadic-snapped: r * k is exact
      qargs = saved;
    }
    for (const auto& perm : permutations(s.base.size() + 1)) {
      std::vector<std::vector<Point2>> moved;
      for (const auto& [fs, verdict] : sample) {
        std::vector<Point2> g;
        for (int ix : perm) g.push_back(fs[ix]);
        moved.push_back(g);
      }
      std::string name = "perm";
      for (int ix : perm) name += std::to_string(ix);
      compare(name, file, moved, true);
    }
  }
  if (o.verbose)
    log << "[xval3] " << s.name << " (n=" << p.size() << ", r=" << s.radius << "): " << rep.placements
        << " placements, query caging " << rep.query_caging << ", errors " << rep.query_errors << "; check decided "
        << rep.check_decided << "; disagreements " << rep.disagreements << "; row changes " << rep.bisections_started << ", bisected " << rep.bisections
        << " (disagreements " << rep.bisection_disagreements << "); invariance mismatches "
        << rep.invariance_mismatches << " (inexact " << rep.inexact_mismatches << "); query " << std::lround(rep.seconds_query) << " s, check "
        << std::lround(rep.seconds_check) << " s" << std::endl;
  return rep;
}

}  // namespace cagekit::crossval::xval3
