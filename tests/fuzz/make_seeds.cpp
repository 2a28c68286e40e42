// The binary seeds of the committed corpus, made by the code that writes such files, so a
// format change can regenerate them: `fuzz_replay --make-seeds tests/fuzz/corpus`.
#include <string>
#include <vector>

#include "components/dem/engine/dem_system.hpp"
#include "components/surface/tape_format.hpp"

namespace tidesurf::fuzz {

void make_seeds(const std::string& corpus) {
  // A tape of 3 facets and 4 samples.
  std::vector<PatchFrame> frames(3);
  TapeWriter w(corpus + "/tape/seed_small.bin", frames);
  for (int k = 0; k < 4; ++k) w.append(60.0 * k, {Vec3(0, 0, -1e-4), Vec3(1e-6, 0, -1e-4), Vec3(0, 1e-6, -2e-4)});
  w.close();
  // A bed of 4 grains resting on the floor, saved after a few steps (contacts in the file).
  using namespace tidesurf::dem;
  DemParams p;
  p.Lx = p.Ly = 1.0;
  std::vector<double> radii{0.05, 0.05, 0.06, 0.04};
  std::vector<Vec3> pos{{0.1, 0.1, 0.05}, {0.2, 0.1, 0.05}, {0.15, 0.2, 0.06}, {0.15, 0.15, 0.15}};
  DemSystem s(p, radii, pos, 3000.0);
  s.set_acceleration([](double) { return Vec3(0, 0, -1e-4); });
  s.step(20);
  s.save(corpus + "/bed/seed_small.bed");
}

}  // namespace tidesurf::fuzz
