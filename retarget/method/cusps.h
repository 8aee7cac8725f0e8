// Cusps: the dominant points of a motion curve, always kept as vertices by the vectorization.
// Two detectors:
//
// 1. The paper's chord-length ratio (paper III.A, eqs. 1–4): for each sample P_i with neighbours
//    P_{i−k} and P_{i+k}, the chord through them has length L_ik (eq. 2), P_i lies d_ik from it
//    (eq. 3), and the curvature is c_ik = d_ik / L_ik (eq. 4). Cusps are the local maxima of c_ik
//    with c_ik ≥ threshold (steps 6–7). Decisions where the paper is vague:
//    - 3D: d_ik is the distance from P_i to the chord's line in space. A 2D curve (z = 0) gives
//      the same numbers as eq. 3.
//    - Local maximum: within ±k samples, no c_j is larger, and no earlier c_j (j in i−k..i−1) is
//      as large; so of a run of equal values the first one is the cusp, and a curve of constant
//      curvature (a circle) has none. "Equal" allows for float rounding of the input points:
//      two values closer than the error that rounding can cause in them count as equal. A sample
//      whose c is within rounding of 0 (the curve does not bend there) is never a cusp, even at
//      threshold 0.
//    - Closed curves: indices wrap (k ≤ (n − 1) / 2). Open curves: samples closer than k to an
//      end are not evaluated (c = 0, support 0) and are never cusps, because a smaller k would
//      measure at another scale than the threshold was chosen for; the ends themselves are
//      vertices anyway.
//    - The threshold is compared in float, the precision it is given in (c = 0.2 passes 0.2).
//    - Degenerate chord (L_ik = 0: P_{i−k} = P_{i+k}, a hairpin or repeated samples): c = +inf
//      when P_i lies off that point, 0 when all three coincide. No NaN.
//    c_ik is invariant under translation, rotation and uniform scale, so one threshold serves
//    curves of any size. For a circle, c_ik = (1 − cos θ) / (2 sin θ) with θ = k · Δ (Δ the
//    angle between neighbouring samples); a corner of interior angle φ with straight arms longer
//    than k samples gives 1 / (2 tan(φ / 2)) at its apex (0.5 for a right angle).
//
// 2. Teh and Chin, "On the detection of dominant points on digital curves", IEEE PAMI 11(8),
//    1989: parameter-free. Implemented as follows (default measure: k-cosine):
//    a. Region of support: start with k = 1 and grow k until (a) l_ik ≥ l_i,k+1 or
//       (b) d_ik / l_ik ≥ d_i,k+1 / l_i,k+1 for d_ik > 0 (≤ for d_ik < 0), with l_ik the chord
//       P_{i−k}P_{i+k} and d_ik the signed distance of P_i from it; k_i = that k. (b) does not
//       apply while d_ik = 0. (OpenCV's approxChainTC89 has (b) the other way round, see
//       opencv/opencv#23099; this follows the paper.) k is capped at (n − 1) / 2 on closed
//       curves and at the samples available on open ones. In 3D the sign of d_ik is the
//       orientation of the triangle (P_{i−k}, P_i, P_{i+k}) relative to the one at k + 1, which
//       is exactly the 2D sign for a planar curve.
//    b. Significance with k = k_i: k-cosine (cos of the angle at P_i between P_{i−k} and
//       P_{i+k}; −1 if either coincides with P_i), k-curvature (the angle between the mean unit
//       step directions of the k_i steps before and after P_i), or 1-curvature (the turning angle
//       at P_i). Angles in radians, in [0, π].
//    c. Points whose 1-curvature is zero (the curve does not turn there; within float rounding)
//       are removed first and take no further part: they can neither be dominant nor suppress
//       another point. (Otherwise the sample next to an obtuse polygon corner, whose region of
//       support spans the neighbouring corners, would out-score and suppress the corner.)
//    d. Non-maxima suppression: P_i survives if no remaining P_j with 1 ≤ |i − j| ≤ k_i / 2 is
//       more significant (equal values both survive).
//    e. A survivor with k_i = 1 is removed when a surviving neighbour beats it: more
//       significant, or equally significant and either with k_j > 1 or preceding it. (Of a run of
//       equal k_i = 1 survivors the first stays.)
//    f. 1-curvature only (its values are discrete, so ties are common): of two adjacent
//       survivors the more significant stays (then the larger k_i, then the earlier); of three or
//       more adjacent survivors only the two ends stay.
//    All passes compare against the values of the previous pass (a parallel algorithm), so the
//    result does not depend on where a closed curve's numbering starts; it can depend on the
//    curve's direction where ties are broken toward the earlier point. On an open curve the ends
//    are always dominant and are not listed. On the chromosome curve (60 points, Teh and Chin's
//    benchmark, in its published order) the k-cosine variant gives the 15 points with ISE 7.20 and
//    maximum error 0.74 that the literature reports for Teh–Chin; traversed the other way its
//    many exact ties resolve differently and give 18 points (ISE 6.79).
//
// 3. Turning points, added to the cusps of both detectors: where the motion doubles back along
//    itself (a punch, a piston stroke, an out-and-back), the chord P_{i−k}P_{i+k} runs along the
//    very line P_i lies on, so d_ik = 0 and c_ik = 0 (Teh–Chin drops such a sample too when the
//    capture repeats it: a zero step has no 1-curvature), and the turn would be cut off. The rule,
//    with s = k (chord ratio) or 1 (Teh–Chin), on the curve with every run of consecutive equal
//    samples (a pause) taken as one sample, its first: the incoming direction a = P_i − P_{i−s}
//    and the outgoing one b = P_{i+s} − P_i turn by at least kTurningAngle (a turning sample);
//    of the turning samples within ±s, the turning point is the one where the path folds back
//    most, 1 − |a + b| / (|a| + |b|) (the apex: beside it one arm is short), the first of those
//    equal within float rounding; and no cusp of the detector lies within ±s samples (it already
//    marks that turn). Open curves: samples closer than s to an end are not evaluated. The rule
//    is invariant under translation, rotation and uniform scale.
//
// Points are metres (any consistent unit) in 2D (z = 0) or 3D; at least 3, finite, else
// InputError. Indices are 0-based sample indices of the given curve.
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace crowd::retarget {

struct ChordRatioParameters {
  int k = 3;                // samples on each side, ≥ 1 (closed: ≤ (n − 1) / 2; open: < n)
  float threshold = 0.25f;  // minimum c_ik of a cusp, ≥ 0 (0.25: a turn sharper than ~53°)
};

enum class SignificanceMeasure { KCosine, KCurvature, OneCurvature };

// A turn of at least this much (rad, 150°) doubles the motion back along itself (rule 3 above).
inline constexpr float kTurningAngle = 2.61799388f;

struct CuspDetection {
  std::vector<int> cusps;           // sample indices of the cusps (dominant points), ascending;
                                    // includes the turning points
  std::vector<int> turning_points;  // the cusps that rule 3 added, ascending
  std::vector<float> significance;  // per sample: c_ik, or the Teh–Chin measure (0 where not evaluated)
  std::vector<int> support;         // per sample: k used on each side (k_i for Teh–Chin), 0 where not evaluated
};

// c_ik at sample i for a given k (allocation-free). i must lie in [0, n) and k ≥ 1 with both
// neighbours on the curve (closed: k ≤ (n − 1) / 2; open: i − k ≥ 0 and i + k < n), else InputError.
float chord_ratio_curvature(std::span<const glm::vec3> points, bool closed, int i, int k);

// Throws InputError naming "k" or "threshold" when the parameters do not fit a curve of n samples.
void validate_chord_ratio_parameters(const ChordRatioParameters& parameters, int n, bool closed);

CuspDetection detect_cusps_chord_ratio(std::span<const glm::vec3> points, bool closed,
                                       const ChordRatioParameters& parameters);

CuspDetection detect_dominant_points_teh_chin(std::span<const glm::vec3> points, bool closed,
                                              SignificanceMeasure measure = SignificanceMeasure::KCosine);

std::string to_string(SignificanceMeasure measure);  // "k-cosine", "k-curvature", "1-curvature"
// The inverse; anything else is an InputError naming `where` and the accepted names.
SignificanceMeasure parse_significance_measure(std::string_view name, const std::string& where);

}  // namespace crowd::retarget
