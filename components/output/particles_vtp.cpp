#include "components/output/particles_vtp.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <stdexcept>

namespace tidesurf {

void write_particles_vtp(const std::string& path, const ParticleSnapshot& s) {
  const std::size_t count = s.position.size();
  if (s.radius.size() != count || s.velocity.size() != count || s.displacement.size() != count ||
      s.moved.size() != count)
    throw std::invalid_argument("particle snapshot for " + path + ": " + std::to_string(count) +
                                " positions but " + std::to_string(s.radius.size()) + " radii, " +
                                std::to_string(s.velocity.size()) + " velocities, " +
                                std::to_string(s.displacement.size()) + " displacements and " +
                                std::to_string(s.moved.size()) + " moved flags");
  const vtkIdType n = static_cast<vtkIdType>(count);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> radius, velocity, displacement;
  vtkNew<vtkIntArray> moved;
  radius->SetName("radius_m");
  velocity->SetName("velocity_mps");
  velocity->SetNumberOfComponents(3);
  displacement->SetName("displacement_m");
  displacement->SetNumberOfComponents(3);
  moved->SetName("moved");
  for (vtkIdType i = 0; i < n; ++i) {
    const Vec3& p = s.position[i];
    pts->SetPoint(i, p.x(), p.y(), p.z());
    verts->InsertNextCell(1, &i);
    radius->InsertNextValue(s.radius[i]);
    const Vec3& v = s.velocity[i];
    velocity->InsertNextTuple3(v.x(), v.y(), v.z());
    const Vec3& d = s.displacement[i];
    displacement->InsertNextTuple3(d.x(), d.y(), d.z());
    moved->InsertNextValue(s.moved[i]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  poly->GetPointData()->AddArray(radius);
  poly->GetPointData()->AddArray(velocity);
  poly->GetPointData()->AddArray(displacement);
  poly->GetPointData()->AddArray(moved);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(poly);
  // Inline base64, not an appended section: Debian's ParaView 5.11 (VTK 9.2) cannot read that with
  // bookworm's expat 2.5.0-1+deb12u2 (examples/README.md, ParaView).
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw std::runtime_error("VTK could not write " + path);
}

}  // namespace tidesurf
