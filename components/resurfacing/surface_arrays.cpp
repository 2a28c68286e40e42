#include "components/resurfacing/surface_arrays.hpp"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>

#include "framework/errors.hpp"

namespace tidesurf {

namespace {
vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  if (!std::filesystem::exists(path)) throw RunError(path + ": no such file (a VTK PolyData surface was expected)");
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> p = r->GetOutput();
  if (!p || p->GetNumberOfCells() == 0) throw RunError(path + ": not a readable VTK PolyData file with cells");
  return p;
}
}  // namespace

void write_with_cell_arrays(const std::string& base, const std::string& out, const std::vector<CellArray>& arrays) {
  vtkSmartPointer<vtkPolyData> p = read_vtp(base);
  const vtkIdType n = p->GetNumberOfCells();
  for (const CellArray& a : arrays) {
    if (static_cast<vtkIdType>(a.values.size()) != n)
      throw RunError(out + ": array " + a.name + " has " + std::to_string(a.values.size()) + " values for " +
                     std::to_string(n) + " facets");
    p->GetCellData()->RemoveArray(a.name.c_str());
    vtkNew<vtkDoubleArray> v;
    v->SetName(a.name.c_str());
    v->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) v->SetValue(i, a.values[static_cast<std::size_t>(i)]);
    p->GetCellData()->AddArray(v);
  }
  const std::string tmp = out + ".tmp.vtp";
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(p);
  // Inline base64, not an appended section: Debian's ParaView 5.11 (VTK 9.2) cannot read that with
  // bookworm's expat 2.5.0-1+deb12u2 (examples/README.md, ParaView).
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw RunError("VTK could not write " + out + " (is the folder writable?)");
  std::filesystem::rename(tmp, out);
}

std::vector<std::vector<double>> read_cell_arrays(const std::string& path, const std::vector<std::string>& names) {
  vtkSmartPointer<vtkPolyData> p = read_vtp(path);
  std::vector<std::vector<double>> out;
  for (const std::string& name : names) {
    vtkDataArray* a = p->GetCellData()->GetArray(name.c_str());
    if (!a) throw RunError(path + ": no cell array '" + name + "'");
    std::vector<double> v(static_cast<std::size_t>(a->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) v[static_cast<std::size_t>(i)] = a->GetComponent(i, 0);
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace tidesurf
