// Accuracy against speed of the self-gravity models on Apophis: slope error of the point mass
// and of mascons (N = 1e3, 1e4, 1e5) against the polyhedron at all 3996 facet centroids.
// Apophis at 2000 kg/m^3 spinning uniformly about body z with period 30.6 h; slope =
// acos(-n . a_hat), a = a_g - w x (w x r) (docs/design.md, no tide). Prints a markdown table.
// Run: build/<dir>/bench/gravity_accuracy
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "components/body/mass_properties.hpp"
#include "components/gravity/mascon_field.hpp"
#include "components/gravity/point_mass_field.hpp"
#include "components/gravity/polyhedron_field.hpp"
#include "components/surface/effective_acceleration.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Best of `reps` full evaluations at all centroids with `threads` threads (s).
double time_eval(const GravityField& g, const std::vector<Vec3>& pts, int threads, int reps,
                 std::vector<FieldValue>* out) {
  omp_set_num_threads(threads);
  double best = 1e300;
  for (int k = 0; k < reps; ++k) {
    const auto t0 = Clock::now();
    std::vector<FieldValue> v = g.evaluate(pts);
    best = std::min(best, seconds_since(t0));
    if (out) *out = std::move(v);
  }
  return best;
}

std::vector<double> slopes_deg(const BodyModel& b, const std::vector<FieldValue>& g,
                               const Vec3& w, int* lofting) {
  std::vector<double> s(g.size());
  *lofting = 0;
  for (std::size_t f = 0; f < g.size(); ++f) {
    const Vec3& r = b.centroids[f];
    const Vec3 a = g[f].acceleration - w.cross(w.cross(r));
    const FacetSlope slope = facet_slope(b.normals[f], a);  // the run's slope definition
    if (slope.lofting) ++*lofting;
    s[f] = rad_to_deg(slope.slope);
  }
  return s;
}

}  // namespace

int main() {
  const auto t_load = Clock::now();
  const BodyModel b = load_body_model(
      std::string(TIDESURF_SOURCE_DIR) + "/data/shapes/apophis_brozovic2018.obj", 2000.0);
  std::printf("Apophis: %zu facets, mass %.4e kg, loaded and checked in %.2f s\n",
              b.facet_count(), b.mass, seconds_since(t_load));
  const Vec3 w(0.0, 0.0, 2.0 * constants::pi / (30.6 * 3600.0));
  const int reps = 3;

  const auto t_poly = Clock::now();
  const PolyhedronField poly(b);
  const double build_poly = seconds_since(t_poly);
  std::vector<FieldValue> ref;
  const double t1_poly = time_eval(poly, b.centroids, 1, reps, &ref);
  const double t2_poly = time_eval(poly, b.centroids, 2, reps, nullptr);
  int loft_ref;
  const std::vector<double> s_ref = slopes_deg(b, ref, w, &loft_ref);
  double smax = 0, smean = 0;
  for (double s : s_ref) {
    smax = std::max(smax, s);
    smean += s / s_ref.size();
  }

  std::printf("\nReference slopes (polyhedron): mean %.2f deg, max %.2f deg, lofting facets %d\n\n",
              smean, smax, loft_ref);
  std::printf("| model | cells | max slope error (deg) | RMS slope error (deg) | build (s) | "
              "all 3996 centroids, 1 thread (ms) | 2 threads (ms) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::printf("| polyhedron (reference) | - | 0 | 0 | %.3f | %.1f | %.1f |\n", build_poly,
              1e3 * t1_poly, 1e3 * t2_poly);

  struct Model {
    std::unique_ptr<GravityField> g;
    double build;
    long cells;
  };
  std::vector<Model> models;
  {
    const auto t0 = Clock::now();
    auto pm = std::make_unique<PointMassField>(constants::G * b.mass);
    models.push_back({std::move(pm), seconds_since(t0), 1});
  }
  for (long n : {1000L, 10000L, 100000L}) {
    const auto t0 = Clock::now();
    auto m = std::make_unique<MasconField>(b, n);
    const long cells = m->cell_count();
    models.push_back({std::move(m), seconds_since(t0), cells});
  }
  for (const Model& m : models) {
    std::vector<FieldValue> v;
    const double t1 = time_eval(*m.g, b.centroids, 1, reps, &v);
    const double t2 = time_eval(*m.g, b.centroids, 2, reps, nullptr);
    int loft;
    const std::vector<double> s = slopes_deg(b, v, w, &loft);
    double emax = 0, e2 = 0;
    for (std::size_t f = 0; f < s.size(); ++f) {
      const double e = std::abs(s[f] - s_ref[f]);
      emax = std::max(emax, e);
      e2 += e * e;
    }
    std::printf("| %s | %ld | %.3f | %.3f | %.3f | %.2f | %.2f |\n", m.g->describe().c_str(),
                m.cells, emax, std::sqrt(e2 / s.size()), m.build, 1e3 * t1, 1e3 * t2);
  }
  return 0;
}
