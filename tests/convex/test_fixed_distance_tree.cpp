// SPDX-License-Identifier: GPL-3.0-or-later
// The certified subdivision of the fixed-distance structure (src/convex/fixed_distance_tree.hpp;
// docs/convex.md, "Fixed base distance (chapter 8)", "Certified subdivision"):
//   - every answer of the tree, at random rational points of certified cells (including points
//     just above and below the certified heights, i.e. near K and near ∂P[θ]), equals
//     CagingSolver::decide_canonical;
//   - the structure with the tree agrees with CagingSolver::decide and with the structure
//     without it on random and near-K placements of random convex polygons;
//   - hostile files: a stored tree with a moved threshold, a wrong edge, a bad split, a cycle, a
//     wrong interval is refused on load (never used).
#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../../src/convex/fixed_distance_tree.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/fixed_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "convex/fixed_distance_support.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;
using namespace cagekit::fixed_test;

namespace {

double polygon_size(const Polygon& P) {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& v : P.vertices())
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  return std::max(xmax - xmin, ymax - ymin);
}

FixedDistanceOptions small_tree() {
  FixedDistanceOptions o;
  o.tree = true;
  o.tree_max_nodes = 6000;
  o.tree_tolerance = 2e-2;
  return o;
}

struct Box {
  std::uint32_t id;
  double tl, th, xl, xh;
  std::size_t interval;
};

// the certified cells of a tree (leaves and inner nodes with a certificate)
std::vector<Box> certified_boxes(const detail::CertifiedTree& T) {
  std::vector<Box> out;
  for (const auto& R : T.roots) {
    std::vector<Box> st{{R.node, R.t_lo, R.t_hi, R.x_lo, R.x_hi, R.interval}};
    while (!st.empty()) {
      const Box b = st.back();
      st.pop_back();
      const auto& n = T.nodes[b.id];
      if (n.kind != 0) out.push_back(b);
      if (n.axis == 0) {
        st.push_back({n.left, b.tl, n.split, b.xl, b.xh, b.interval});
        st.push_back({n.right, n.split, b.th, b.xl, b.xh, b.interval});
      } else if (n.axis == 1) {
        st.push_back({n.left, b.tl, b.th, b.xl, n.split, b.interval});
        st.push_back({n.right, b.tl, b.th, n.split, b.xh, b.interval});
      }
    }
  }
  return out;
}

}  // namespace

// Tree answers at random points of certified cells == the exact canonical decision.
TEST(FixedDistanceTree, AnswersEqualExactCanonicalDecision) {
  const std::uint64_t seed = test::test_seed(20261214);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  int polygons = 0, answered = 0, caging = 0, compared = 0;
  for (std::size_t n : {3, 4, 5, 6, 8, 10, 12, 16, 24}) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const double d = pick_distance(P, 0.55 + 0.25 * U(rng));
    SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n) + " d " + std::to_string(d));
    std::optional<CagingSolver> solver;
    try {
      solver.emplace(P, d);
    } catch (const InputError& e) {
      ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
      continue;
    }
    if (!solver->skipped().empty()) continue;
    const auto curves = two_finger_equilibrium_curves(solver->space(), EquilibriumOptions{true});
    const detail::FloatWalker W(solver->space(), curves);
    detail::TreeOptions o;
    o.max_nodes = 4000;
    o.tolerance = 2e-2;
    const double size = polygon_size(P);
    detail::CertifiedTree T = detail::CertifiedTree::build(W, size, o);
    std::string why;
    ASSERT_TRUE(T.verify(W, &why)) << why;  // a freshly built tree verifies
    T.index(W.interval_count());
    ++polygons;
    auto boxes = certified_boxes(T);
    std::shuffle(boxes.begin(), boxes.end(), rng);
    if (boxes.size() > 25) boxes.resize(25);
    for (const auto& b : boxes) {
      const auto& nd = T.nodes[b.id];
      for (int s = 0; s < 4; ++s) {
        const double t = b.tl + (b.th - b.tl) * U(rng), x = b.xl + (b.xh - b.xl) * U(rng);
        // heights around the certificate's thresholds and the chain (doubles taken exactly)
        double xr, yr, xl, yl;
        W.vertex_at(b.interval, static_cast<std::size_t>(nd.edge), t, xr, yr);
        W.vertex_at(b.interval, (static_cast<std::size_t>(nd.edge) + 1) % P.size(), t, xl, yl);
        const double chain = yl + (x - xl) * (yr - yl) / (xr - xl);
        double y = chain + size * (-0.002 + 0.06 * U(rng) * U(rng));
        if (nd.kind == 1 && s == 1 && nd.has_free) y = nd.free_from + nd.shear * x + size * 1e-6 * U(rng);
        if (nd.kind == 1 && s == 2 && nd.has_cage) y = nd.cage_to + nd.shear * x - size * 1e-6 * U(rng);
        const int a = T.query(W, b.interval, {t, t}, {x, x}, {y, y});
        if (a == 0) continue;
        ++answered;
        const CanonicalDecision r = solver->decide_canonical(Orientation::from_t(Exact(t)), ExactPoint2{Exact(x), Exact(y)});
        ++compared;
        caging += a > 0;
        EXPECT_EQ(a > 0 ? CageVerdict::caging : CageVerdict::non_caging, r.verdict)
            << "tree vs decide_canonical at t = " << t << ", c = (" << x << ", " << y << "), node " << b.id
            << " kind " << int(nd.kind) << ": " << r.reason;
      }
    }
  }
  std::cout << "[fixed distance tree] seed " << seed << ": " << polygons << " polygons, " << compared
            << " tree answers compared with decide_canonical (" << caging << " caging)\n";
  EXPECT_GT(polygons, 4);
  EXPECT_GT(answered, 50);
}

// The structure with the tree == CagingSolver::decide == the structure without it.
TEST(FixedDistanceTree, StructureWithTreeAgreesWithDirectAndOldPath) {
  const std::uint64_t seed = test::test_seed(4242);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  int placements = 0, tree = 0, near = 0;
  for (std::size_t n : {3, 4, 6, 8, 12, 16, 32, 64}) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const double d = pick_distance(P, 0.6);
    SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n));
    std::optional<FixedDistanceStructure> S, Old;
    std::optional<CagingSolver> solver;
    try {
      FixedDistanceOptions o = small_tree();
      if (n > 16) o.tree_max_nodes = 1500;
      S.emplace(P, d, o);
      Old.emplace(P, d);
      solver.emplace(P, d);
    } catch (const InputError& e) {
      ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
      continue;
    }
    const Exact de(d);
    const double size = polygon_size(P);
    auto check = [&](const Point2& a, const Point2& b, const Point2& c) {
      if (P.locate(a) < 0 || P.locate(b) < 0 || P.locate(c) < 0) return;
      ++placements;
      const auto x = S->query(a, b, c), y = Old->query(a, b, c);
      EXPECT_EQ(x.verdict, y.verdict) << x.method << " vs " << y.method;
      if (x.method.rfind("certified subdivision", 0) == 0) ++tree;
      if (x.verdict == FixedDistanceVerdict::not_applicable) return;
      const auto r = direct_decide(*solver, a, b, c, de);
      EXPECT_EQ(x.verdict == FixedDistanceVerdict::caging, r == CageVerdict::caging) << x.method;
    };
    for (int k = 0; k < (n <= 16 ? 6 : 3); ++k) {
      const auto B = random_base(P, d, rng);
      if (!B) continue;
      for (int j = 0; j < 6; ++j)
        if (const auto c = third_above(P, *B, 0.05 + 0.9 * U(rng), size * 0.05 * U(rng))) check(B->a, B->b, *c);
      for (double frac : {0.3, 0.6}) {
        const auto hb = boundary_heights(P, *solver, *B, frac, de, 1e-9 * size);
        if (!hb) continue;
        ++near;
        for (double off : {-1e-7, -2e-9, 2e-9, 1e-7})
          if (const auto c = third_above(P, *B, frac, 0.5 * (hb->first + hb->second) + off * size)) check(B->a, B->b, *c);
      }
    }
  }
  std::cout << "[fixed distance tree structure] seed " << seed << ": " << placements << " placements, " << tree
            << " answered by the tree, " << near << " columns near K\n";
  EXPECT_GT(placements, 50);
}

// A stored tree is verified on load: tampering is refused, never used.
TEST(FixedDistanceTree, HostileTreeFilesAreRefused) {
  std::mt19937_64 rng(77);
  const Polygon P = test::random_convex_polygon(rng, 8);
  const double d = pick_distance(P, 0.6);
  FixedDistanceOptions o = small_tree();
  o.tree_max_nodes = 20000;
  const FixedDistanceStructure S(P, d, o);
  ASSERT_GT(S.tree_info().certified, 0u);
  std::stringstream ss;
  S.save(ss);
  const std::string text = ss.str();
  {
    std::istringstream in(text);
    const auto L = FixedDistanceStructure::load(in, P, o);
    EXPECT_EQ(L.tree_info().nodes, S.tree_info().nodes);
    EXPECT_EQ(L.tree_info().certified, S.tree_info().certified);
  }
  {  // without the option the stored tree is ignored
    std::istringstream in(text);
    const auto L = FixedDistanceStructure::load(in, P);
    EXPECT_EQ(L.tree_info().nodes, 0u);
  }
  const nlohmann::json j = nlohmann::json::parse(text);
  const auto& nodes = j["tree"]["nodes"];
  // the first nodes of each certificate kind
  long free_node = -1, cage_node = -1, edge_node = -1, inner = -1;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& a = nodes[i];
    if (a[4] == 1 && !a[8].is_null() && free_node < 0) free_node = static_cast<long>(i);
    if (a[4] == 1 && !a[7].is_null() && cage_node < 0) cage_node = static_cast<long>(i);
    if (a[4] == 2 && edge_node < 0) edge_node = static_cast<long>(i);
    if (a[0] != -1 && inner < 0) inner = static_cast<long>(i);
  }
  ASSERT_TRUE(free_node >= 0 || edge_node >= 0);
  ASSERT_GE(inner, 0);
  int refused = 0;
  auto rejects = [&](auto&& f, const std::string& what) {
    nlohmann::json k = j;
    f(k);
    std::istringstream in(k.dump());
    try {
      FixedDistanceStructure::load(in, P, o);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_TRUE(e.code() == InputErrorCode::parse_error || e.code() == InputErrorCode::bad_parameter) << what;
    }
  };
  // a non-caging threshold moved down onto P: would claim "not caging" for caging placements
  if (free_node >= 0)
    rejects([&](nlohmann::json& k) { k["tree"]["nodes"][free_node][8] = k["tree"]["nodes"][free_node][8].get<double>() - 0.5; },
            "free_from lowered");
  if (cage_node >= 0)
    rejects([&](nlohmann::json& k) { k["tree"]["nodes"][cage_node][7] = k["tree"]["nodes"][cage_node][7].get<double>() + 10; },
            "cage_to raised");
  // a non-caging claim above a non-triangular edge moved to another edge
  if (edge_node >= 0)
    rejects([&](nlohmann::json& k) {
      auto& e = k["tree"]["nodes"][edge_node][5];
      e = (e.get<int>() + 1) % static_cast<int>(P.size());
    }, "kind-2 edge changed");
  // a caging claim invented on a non-caging cell
  if (free_node >= 0)
    rejects([&](nlohmann::json& k) { k["tree"]["nodes"][free_node][7] = k["tree"]["nodes"][free_node][8].get<double>() + 1; },
            "cage_to invented");
  const long any = free_node >= 0 ? free_node : edge_node;
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][inner][1] = 1e9; }, "split outside its box");
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][inner][2] = inner; }, "child is its parent");
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][inner][2] = 0; k["tree"]["nodes"][inner][3] = 0; }, "child index 0");
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][inner][0] = 5; }, "bad axis");
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][any][4] = 7; }, "bad kind");
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][any].erase(3); }, "short node");
  rejects([&](nlohmann::json& k) { k["tree"]["nodes"][any][6] = "x"; }, "shear not a number");
  rejects([&](nlohmann::json& k) { k["tree"]["roots"][0][0] = k["tree"]["roots"][0][0].get<int>() + 1; }, "root interval");
  rejects([&](nlohmann::json& k) { k["tree"]["roots"][0][1] = -1e6; }, "root t-range beyond its interval");
  rejects([&](nlohmann::json& k) { k["tree"]["roots"][0][5] = 1u << 30; }, "root node out of range");
  rejects([&](nlohmann::json& k) { k["tree"]["roots"][1][5] = k["tree"]["roots"][0][5]; }, "two roots share a node");
  rejects([&](nlohmann::json& k) { k["tree"] = 3; }, "tree not an object");
  rejects([&](nlohmann::json& k) { k["tree"].erase("nodes"); }, "no nodes");
  std::cout << "[fixed distance tree files] " << refused << " tampered files refused\n";
}
