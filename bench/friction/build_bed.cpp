// Build a settled bed in an L x L box (seed 1, default DemParams/BedSpec apart from box and count):
//   build_bed L COUNT [verbose]  -> writes L_bed.bin. Used for the deeper-bed friction-angle run.
// CMake target build_bed (bench/CMakeLists.txt).
#include "components/dem/patch/bed_builder.hpp"
#include <cstdio>
#include <chrono>
using namespace tidesurf; using namespace tidesurf::dem;
int main(int argc,char**argv){
  DemParams p; double L=atof(argv[1]); p.Lx=p.Ly=L;
  BedSpec b; b.count=atoi(argv[2]); b.verbose=argc>3;
  auto t0=std::chrono::steady_clock::now();
  BedReport r; DemSystem s=build_bed(p,b,1,&r);
  double sec=std::chrono::duration<double>(std::chrono::steady_clock::now()-t0).count();
  printf("wall %.1f s, steps %ld, sim %.1f s, H %.2f\n%s", sec,(long)r.steps,r.simulated_time,r.column_height,r.stages.c_str());
  printf("rho_g %.1f phi %.4f por %.4f bulk %.1f depth %.3f coord %.3f contacts %zu floor %zu KE %.3e pairs %zu\n",r.grain_density,r.packing_fraction,r.porosity,r.bulk_density,r.depth,r.coordination,r.contacts,r.floor_contacts,r.kinetic_energy,s.contacts().pairs.size());
  s.save(argv[1]+std::string("_bed.bin"));
}
