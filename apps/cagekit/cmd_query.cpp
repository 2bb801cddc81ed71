// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit query POLYGON [--radius R] [--json]`: exact caging verdicts for batches of finger
// placements (cli-contract.md). Two-finger lines use the preprocessed structure of thesis
// chapter 3 (two_finger::CagingQuery); three-finger lines are decided one by one by
// three_finger::PlacementDecider (an exact two-finger sub-cage test, then the exact connectivity
// graph G_δ, or with --three-finger-method certify the certifying search).
// Disk fingers (--radius R > 0; docs/two-finger.md, "Disk fingers"): the exact theorems that apply
// (two fingers never cage a convex polygon; a finger in a bounded pocket of F_R cages), then the
// certified sandwich P ⊕ Q_in ⊆ P_R ⊆ P ⊕ Q_out decided by the exact point-finger structures
// (two_finger::DiskFingerDecider, built once per run; two-finger lines also snapped to the exact
// equilibrium-grasp distances of P_R), and only for lines it leaves undecided the sound
// certifying search, whose verdicts are proofs; an undecided line stops the run (exit 1).
// Unequal disks (--radius R --radius2 S, an extension; two-finger lines only): exact theorems
// and the monotonicity sandwich between the equal radii min(R, S) and max(R, S)
// (two_finger::UnequalDiskDecider), then the certifying search with one radius per finger.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/convex/fixed_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "cagekit/two_finger/unequal_disks.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {
namespace {

// A line that the exact algorithms cannot answer yet. Not an invalid line (the input is fine),
// so it must not become "invalid: ..."; it aborts the run with an error instead.
struct UnsupportedLine {
  std::string message;
};
// A three-finger line whose certificate ran out of budget (a critical placement): the run
// stops with an internal-error exit code rather than print a verdict it cannot prove.
struct UndecidedLine {
  std::string message;
};

// A certified distance enclosure as JSON: [lo, hi], hi null when unbounded.
nlohmann::json bounds_json(const two_finger::DistanceBounds& b) {
  nlohmann::json j = nlohmann::json::array();
  j.push_back(b.lo);
  if (std::isfinite(b.hi)) j.push_back(b.hi); else j.push_back(nullptr);
  return j;
}

// The sound certifying search for a disk-finger line the exact deciders left undecided (one
// radius per finger); `note` says why they did not decide, `hint` ends the message of a line the
// search cannot decide either (which stops the run: query never prints unknown). `v` keeps the
// details the deciders already filled in (certified distance bounds, kind).
Verdict certify_disk_line(Verdict v, const Polygon& p, const std::vector<Point2>& f, const std::vector<double>& radii,
                          double budget, const std::string& what, std::size_t line, const std::string& note,
                          const std::string& hint, bool want_json) {
  certify::SearchOptions so;
  so.time_limit_seconds = budget;
  so.max_cells = 40'000'000;
  so.max_levels = 12;
  const auto res = certify::certify_cage(p, f, radii, so);
  if (res.verdict == certify::CageVerdict::unknown)
    throw UndecidedLine{what + " arrangement #" + std::to_string(line) +
                        " could not be decided by the certifying search (" + res.reason +
                        (note.empty() ? std::string() : "; sandwich: " + note) + "; --budget " +
                        std::to_string(budget) + " s): " + hint + "; nothing was guessed"};
  v.verdict = res.verdict == certify::CageVerdict::caging ? "caging" : "not-caging";
  if (want_json) {
    v.detail["method"] = "certifying search (sound): " + res.reason;
    if (!note.empty()) v.detail["sandwich"] = note;
    v.detail["seconds"] = res.seconds;
  }
  return v;
}

// --radius R --radius2 S with R != S: two-finger lines only.
void run_unequal_query(const Polygon& p, double r, double s, bool want_json, double budget, bool sandwich) {
  const Exact r2a = parse_radius(r);
  const Exact r2b = parse_radius(s, "--radius2");
  const Exact r2 = r2a < r2b ? r2a : r2b;  // lines parsed for the smaller radius, fingers checked below
  std::unique_ptr<two_finger::UnequalDiskDecider> decider;  // built on first use
  std::size_t line = 0;
  auto decide = [&](const std::vector<Point2>& f) {
    ++line;
    if (f.size() != 2)
      throw InputError(InputErrorCode::bad_finger,
                       "--radius2 applies to two-finger lines only (three fingers need one radius)");
    if (!p.admits_disk(f[0], r2a)) throw InputError(InputErrorCode::bad_finger, "finger a penetrates the polygon (--radius)", 0);
    if (!p.admits_disk(f[1], r2b)) throw InputError(InputErrorCode::bad_finger, "finger b penetrates the polygon (--radius2)", 1);
    Verdict v;
    std::string note;
    if (sandwich) {
      if (!decider) decider = std::make_unique<two_finger::UnequalDiskDecider>(p, r, s);
      two_finger::DiskQueryOptions dq;
      dq.bounds = want_json;
      const auto d = decider->decide(f[0], f[1], dq);
      if (want_json) {
        if (d.critical_max.known()) v.detail["critical_max_distance_bounds"] = bounds_json(d.critical_max);
        if (d.critical_min.known()) v.detail["critical_min_distance_bounds"] = bounds_json(d.critical_min);
        if (d.kind_known) v.detail["kind"] = two_finger::to_string(d.kind);
      }
      if (d.verdict != two_finger::DiskVerdict::undecided) {
        v.verdict = d.verdict == two_finger::DiskVerdict::caging ? "caging" : "not-caging";
        if (want_json) {
          v.detail["method"] = d.method;
          v.detail["seconds"] = d.seconds;
        }
        return v;
      }
      note = d.method;
    }
    return certify_disk_line(std::move(v), p, f, {r, s}, budget, "unequal-disk", line, note,
                             "it lies on or extremely near a critical placement", want_json);
  };
  try {
    exit_code_slot() = run_batch(std::cin, std::cout, p, r2, want_json, decide);
  } catch (const UndecidedLine& u) {
    std::cout.flush();
    throw std::runtime_error(u.message);
  }
}

}  // namespace

void add_query_command(CLI::App& app) {
  auto* sub = app.add_subcommand("query", "Exact caging verdicts for finger placements read from stdin");
  auto path = std::make_shared<std::string>();
  auto radius = std::make_shared<double>(0.0);
  auto json = std::make_shared<bool>(false);
  sub->add_option("POLYGON", *path, "polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--radius", *radius, "finger radius (default 0: point fingers)");
  auto radius2 = std::make_shared<double>(0.0);
  auto* radius2_opt = sub->add_option(
      "--radius2", *radius2,
      "radius S of the second finger (two-finger lines only; default: --radius); the first finger has --radius");
  sub->add_flag("--json", *json, "one JSON object per line, with kind and critical distances");
  auto budget = std::make_shared<double>(60.0);
  sub->add_option("--budget", *budget,
                  "three-finger and disk-finger lines: time limit in seconds of the certificate per "
                  "placement (docs/three-finger.md); an undecided placement stops the run with an error")
      ->capture_default_str();
  auto method3 = std::make_shared<std::string>("graph");
  sub->add_option("--three-finger-method", *method3,
                  "three-finger lines: 'graph' (exact connectivity graph G_δ) or 'certify' (certifying search)")
      ->check(CLI::IsMember({"graph", "certify"}))
      ->capture_default_str();
  auto disk_method = std::make_shared<std::string>("sandwich");
  sub->add_option("--disk-method", *disk_method,
                  "disk-finger lines: 'sandwich' (exact point-finger structures on certified inner/outer "
                  "polygons of P ⊕ D_R, the certifying search only inside the gap) or 'certify' (the search alone)")
      ->check(CLI::IsMember({"sandwich", "certify"}))
      ->capture_default_str();
  auto structure_path = std::make_shared<std::string>();
  sub->add_option("--structure", *structure_path,
                  "convex polygon, point fingers: a structure file of `cagekit preprocess`; three-finger lines "
                  "with two fingers at exactly its distance d use it, all other lines the direct path");
  set_example(sub,
              "echo '0 0 10 0' | cagekit query examples/hourglass.json --json\n"
              "  echo '4.45 4.5 1.13 4.5' | cagekit query examples/hourglass.json --radius 0.25 --radius2 0.5   # unequal disks");
  sub->callback([path, radius, radius2, radius2_opt, json, budget, method3, disk_method, structure_path] {
    const Polygon p = read_polygon(*path);
    const bool unequal = radius2_opt->count() > 0 && *radius2 != *radius;
    if (unequal) {
      if (!structure_path->empty())
        throw InputError(InputErrorCode::bad_parameter, "--structure: point fingers only (no --radius2)");
      run_unequal_query(p, *radius, *radius2, *json, *budget, *disk_method == "sandwich");
      return;
    }
    // Fixed base distance (thesis ch. 8): loaded and validated against the polygon up front.
    std::optional<convex::FixedDistanceStructure> fixed;
    if (!structure_path->empty()) {
      if (!p.is_convex())
        throw InputError(InputErrorCode::bad_parameter,
                         "--structure: the polygon is not convex (the fixed-distance structure is for convex polygons)");
      if (*radius > 0)
        throw InputError(InputErrorCode::bad_parameter, "--structure: point fingers only (--radius 0)");
      std::ifstream sf(*structure_path);
      if (!sf) throw InputError(InputErrorCode::unreadable_file, "cannot read structure file " + *structure_path);
      // a stored certified subdivision is re-verified on load and then used (docs/formats.md)
      convex::FixedDistanceOptions fo;
      fo.tree = true;
      fixed = convex::FixedDistanceStructure::load(sf, p, fo);
    }
    const Exact r2 = parse_radius(*radius);
    const bool want_json = *json;
    const bool disks = *radius > 0;
    std::optional<two_finger::CagingQuery> q;  // point fingers: the exact structure of chapter 3
    if (!disks) q = two_finger::CagingQuery::build(p);
    std::unique_ptr<three_finger::PlacementDecider> three;  // built on the first three-finger line
    std::size_t line = 0;
    const bool convex = p.is_convex();
    std::unique_ptr<two_finger::DiskFingerDecider> sandwich;  // disk fingers: built on first use
    // Disk fingers: exact theorems first, then the sound certifying search.
    auto decide_disks = [&](const std::vector<Point2>& f) {
      Verdict v;
      if (f.size() == 2 && convex) {
        // P convex => P ⊕ D_R convex, and two points never cage a convex set (thesis ch. 1, 4).
        v.verdict = "not-caging";
        if (want_json) {
          v.detail["method"] = "theorem: two fingers never cage a convex polygon";
          v.detail["kind"] = "none";
        }
        return v;
      }
      std::string sandwich_note;
      if (*disk_method == "sandwich") {
        if (!sandwich) sandwich = std::make_unique<two_finger::DiskFingerDecider>(p, *radius);
        two_finger::DiskQueryOptions dq;
        dq.bounds = want_json;
        const auto d = sandwich->decide(f, dq);
        if (want_json && f.size() == 2) {
          // certified enclosures (outward rounded) of P_R's critical distances
          if (d.critical_max.known()) v.detail["critical_max_distance_bounds"] = bounds_json(d.critical_max);
          if (d.critical_min.known()) v.detail["critical_min_distance_bounds"] = bounds_json(d.critical_min);
          if (d.kind_known) v.detail["kind"] = two_finger::to_string(d.kind);
          if (!d.critical_max_exact.empty()) v.detail["critical_max_distance_exact"] = d.critical_max_exact;
          if (!d.critical_min_exact.empty()) v.detail["critical_min_distance_exact"] = d.critical_min_exact;
        }
        if (d.verdict != two_finger::DiskVerdict::undecided) {
          v.verdict = d.verdict == two_finger::DiskVerdict::caging ? "caging" : "not-caging";
          if (want_json) {
            v.detail["method"] = d.sides > 0 ? (d.snapped ? "sandwich+snap" : "sandwich") : d.method;
            if (d.sides > 0) {
              v.detail["sides"] = d.sides;
              v.detail["reason"] = d.method;
            }
            v.detail["seconds"] = d.seconds;
          }
          return v;
        }
        sandwich_note = d.method;
      }
      return certify_disk_line(std::move(v), p, f, std::vector<double>(f.size(), *radius), *budget, "disk-finger", line,
                               sandwich_note,
                               "it lies on or extremely near a critical placement, or a finger touches the part "
                               "where the escape must start with a rotation",
                               want_json);
    };
    auto decide = [&](const std::vector<Point2>& f) {
      ++line;
      if (disks) return decide_disks(f);
      if (f.size() == 3) {
        std::string structure_note;
        if (fixed) {
          const auto a = fixed->query(f[0], f[1], f[2]);
          if (a.verdict != convex::FixedDistanceVerdict::not_applicable) {
            Verdict v;
            v.verdict = a.verdict == convex::FixedDistanceVerdict::caging ? "caging" : "not-caging";
            if (want_json) {
              v.detail["method"] = "structure";
              v.detail["structure_method"] = a.method;
            }
            return v;
          }
          structure_note = a.method;
        }
        if (!three) {
          three_finger::PlacementOptions po;
          po.time_limit_seconds = *budget;
          if (*method3 == "certify") po.method = three_finger::PlacementMethod::certify;
          three = std::make_unique<three_finger::PlacementDecider>(p, po);
        }
        const auto d = three->decide(f[0], f[1], f[2]);
        if (d.verdict == three_finger::PlacementVerdict::undecided && !d.graph_not_applicable.empty())
          throw UnsupportedLine{"three-finger arrangement #" + std::to_string(line) +
                                ": the exact connectivity graph does not support this input (" +
                                d.graph_not_applicable + ") and the certifying search did not decide it within --budget " +
                                std::to_string(*budget) + " s"};
        if (d.verdict == three_finger::PlacementVerdict::undecided)
          throw UndecidedLine{"three-finger arrangement #" + std::to_string(line) +
                              " could not be certified within --budget " + std::to_string(*budget) +
                              " s (it lies on or extremely near the caging curve K(a, b)); nothing was guessed (" +
                              d.method + ")"};
        Verdict v;
        v.verdict = d.verdict == three_finger::PlacementVerdict::caging ? "caging" : "not-caging";
        if (want_json) {
          v.detail["method"] = d.method;
          v.detail["seconds"] = d.seconds;
          if (fixed) v.detail["structure"] = structure_note;
        }
        return v;
      }
      two_finger::QueryOptions qo;
      qo.exact_values = want_json;
      const auto r = q->query(f[0], f[1], qo);
      Verdict v;
      v.verdict = r.caging ? "caging" : "not-caging";
      if (want_json) {
        v.detail["kind"] = two_finger::to_string(r.kind);
        v.detail["critical_max_distance"] = r.critical_max_distance.value;
        v.detail["critical_min_distance"] = r.critical_min_distance.value;
        v.detail["critical_max_distance_squared"] = r.critical_max_distance.squared;
        v.detail["critical_min_distance_squared"] = r.critical_min_distance.squared;
      }
      return v;
    };
    try {
      exit_code_slot() = run_batch(std::cin, std::cout, p, r2, want_json, decide);
    } catch (const UnsupportedLine& u) {
      std::cout.flush();
      throw InputError(InputErrorCode::unsupported, u.message);
    } catch (const UndecidedLine& u) {
      std::cout.flush();
      throw std::runtime_error(u.message);
    }
  });
}

}  // namespace cagekit::cli
