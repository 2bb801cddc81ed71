// SPDX-License-Identifier: GPL-3.0-or-later
// Internal, CGAL-free interface to the exact arrangement of algebraic curves used by
// caging_set.cpp (thesis section 5.3: the arrangement A(E_P(a, b) \ P) of the equilibrium
// curves and ∂P). The only translation unit that includes CGAL's algebraic machinery is
// arrangement_cgal.cpp (CGAL::Arr_algebraic_segment_traits_2 over GMP integers): it costs
// about a minute and ~2 GB of compiler memory, so nothing else may include it.
//
// Exactness: every curve is given by a polynomial with integer coefficients, every point by
// coordinates in one field Q(sqrt D); the arrangement, the face structure, the exact check that
// a sample point is strictly inside its face, and the vertex/edge incidences are exact
// (CGAL's algebraic kernel: isolating intervals refined on demand, exact root arithmetic).
// Doubles appear only in polylines (drawing, areas) and in *proposing* sample coordinates,
// which are then verified exactly.
#pragma once

#include <cstddef>
#include <ctime>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gmpxx.h>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/three_finger/quadratic_number.hpp"

namespace cagekit::three_finger::detail {

/// Thread CPU time in seconds, for the reported phase timings (the machine is shared: wall time
/// measures the neighbours too).
struct ThreadCpuClock {
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};
inline double cpu_seconds_since(double t0) { return ThreadCpuClock::now() - t0; }

/// sum of c x^i y^j over the terms (i, j, c), integer coefficients.
struct IntPoly2 {
  std::vector<std::tuple<int, int, mpz_class>> terms;
};

/// One input of the arrangement.
struct ArrInput {
  enum class Kind {
    whole_curve,     // the whole (bounded) real curve of `poly` (circles, limaçons)
    line_piece,      // the part of one line of `poly` between p and q (no singular point of
                     // `poly` strictly inside: the caller splits at the conjugate crossing)
    polygon_edge,    // a rational segment p q of ∂P (poly unused)
    curve_pieces,    // the covered part of the (bounded) real curve of `poly`: the curve is cut
                     // at `cuts` (exact points on it); a chain of the cut curve (a maximal
                     // connected part without a cut point or a singular point inside) is kept
                     // unless a sample of `samples` lies on it with covered = false and none
                     // with covered = true (unsampled and conflicting chains are kept)
  };
  Kind kind = Kind::whole_curve;
  IntPoly2 poly;
  QPoint p, q;
  std::vector<QPoint> cuts;                         // curve_pieces only
  std::vector<std::pair<QPoint, bool>> samples;     // curve_pieces only: (point, covered)
  long tag = -1;  // the caller's id, returned on every arrangement edge the input covers
  /// Optional: a disk (centre, radius; doubles, already padded outwards) containing the whole
  /// real curve of `poly` (limaçons); radius < 0: none. Only speeds up clipping.
  double bound_cx = 0, bound_cy = 0, bound_r = -1;
};

struct ArrOptions {
  /// Each arrangement edge is sampled at this many interior x values for its polyline
  /// (drawing and areas only).
  int polyline_points = 12;
  /// When > 0: at least one polyline point per this x-distance (up to 400 per edge).
  double polyline_step = 0;
  /// Interior points from shared vertical lines first (one exact point per crossing edge per
  /// line), the per-face nearest-edge search only for faces they miss. false: the per-face
  /// search for every face (the earlier method, kept as the reference for tests).
  bool shared_lines = true;
  /// Also a second sample per face (ArrFace::second_sample).
  bool second_samples = true;
  /// Clipping of the curve inputs (every kind except polygon_edge) before the sweep: the parts
  /// of their x-monotone arcs lying STRICTLY in one of the open half-planes a x + b y + c > 0
  /// of `clip_outside`, or strictly inside the polygon bounded by the polygon_edge inputs
  /// (when `clip_polygon_interior`), are not inserted. Exact: each arc's x-range is cut where
  /// its curve meets the clip lines and polygon edge lines (a conservative double bounding box
  /// only decides which of them can meet it), every piece is classified exactly at one interior
  /// point, and the arc is split where the verdict changes; anything not certified (vertical
  /// arcs, a sample abscissa at an event of the curve, no bounding box) is kept. The
  /// caller proves that no dropped part can lie on the boundary of the set it labels
  /// (caging_set.cpp: Theorem 5.2.1 and the translation-escape lemma).
  struct HalfPlane {
    mpq_class a, b, c;  // outside: a x + b y + c > 0
  };
  std::vector<HalfPlane> clip_outside;
  bool clip_polygon_interior = false;
  /// Pockets (with clip_polygon_interior): a sub-arc strictly inside the simple polygon
  /// `vertices` (h_i, chain of P ..., h_j, closed by the lid h_j -> h_i) from which, for one of
  /// `directions` u, the ray {c - t u : t > 0} crosses no chain edge is not inserted. The arc
  /// is also cut at the lid's line and at the lines through every pocket vertex parallel to each
  /// u (where that ray test can change), so one exact sample decides each sub-arc. The caller
  /// proves the dropped parts are off the boundary it labels (caging_set.cpp, "Pockets").
  struct Pocket {
    std::vector<std::pair<mpq_class, mpq_class>> vertices;
    std::vector<std::pair<mpq_class, mpq_class>> directions;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box (exact: vertices of P are doubles)
  };
  std::vector<Pocket> clip_pockets;
  /// Two-level clip (same kept parts, fewer exact samples): cut each arc at the half-plane
  /// lines first and drop the intervals outside one of them whole; only the others are cut at
  /// the polygon's edges and pocket lines. false: every cut at once, every test at every
  /// sample (the earlier clip; tests compare the two).
  bool clip_two_level = true;
};

/// One edge of the arrangement (both halfedges).
struct ArrEdge {
  std::vector<long> tags;        // inputs covering the edge (several when curves overlap)
  std::size_t face_left = 0;     // face to the left of the edge directed source -> target
  std::size_t face_right = 0;
  std::string source, target;    // exact end points (CGAL algebraic notation)
  Point2 source_d, target_d;     // their double approximations
  std::vector<Point2> polyline;  // source ... target (drawing)
  Point2 midpoint;               // a point of the edge's interior (double approximation)
};

/// One face. A bounded face's samples are rational points (exact doubles) verified exactly to
/// lie strictly inside the face.
struct ArrFace {
  bool unbounded = false;
  bool has_sample = false, has_second_sample = false;
  Point2 sample, second_sample;
  /// Outer boundary then holes: each a cycle of (edge, forward) with forward = the halfedge
  /// runs source -> target. Unbounded face: only holes.
  std::vector<std::vector<std::pair<std::size_t, bool>>> boundary;
  double area = 0;  // from the polylines (reports only); unbounded face: 0
};

struct ArrResult {
  std::vector<ArrEdge> edges;
  std::vector<ArrFace> faces;
  std::size_t vertices = 0;
  /// Sample phase: vertical lines cut (one exact point per crossing edge), lines skipped (every
  /// face on them already sampled), faces left to the per-face nearest-edge search.
  std::size_t slab_lines = 0, slab_lines_skipped = 0, faces_searched = 0;
  /// Faces sampled only by the last resort (every double x0 in a halfedge's exact x-range).
  std::size_t faces_sampled_by_ulps = 0;
  /// curve_pieces inputs: x-monotone arcs (after cutting) kept / dropped, and chains kept
  /// because no sample decided them (unsampled) or samples disagreed (conflicting).
  std::size_t piece_arcs_kept = 0, piece_arcs_dropped = 0, piece_chains_unsampled = 0,
              piece_chains_conflicting = 0;
  /// Clipping (ArrOptions::clip_outside / clip_polygon_interior): curve arcs seen, arcs
  /// dropped whole by their bounding box alone, sub-arcs after the exact splits kept /
  /// dropped (outside a half-plane, inside the polygon), exact intersection calls.
  std::size_t clip_arcs = 0, clip_dropped_by_box = 0, clip_subarcs_kept = 0,
              clip_subarcs_outside = 0, clip_subarcs_inside = 0, clip_intersections = 0,
              clip_subarcs_pocket = 0;
  double seconds_clip = 0;
  double seconds_build = 0, seconds_samples = 0, seconds_polylines = 0;
};

/// Builds the arrangement of the inputs. Throws InputError(unsupported) when CGAL rejects an
/// input (e.g. an end point not on its curve: a caller bug).
ArrResult build_arrangement(const std::vector<ArrInput>& inputs, const ArrOptions& options = {});

}  // namespace cagekit::three_finger::detail
