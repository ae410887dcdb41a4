#include "mesh/vtk_export.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkIdList.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace untangle::mesh {

namespace {

// Orthonormal frame (u, v) perpendicular to the unit axis w.
void perpendicular_frame(const Vec3& w, Vec3& u, Vec3& v) {
  const Vec3 helper = std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = w.cross(helper).normalized();
  v = w.cross(u);
}

// One capsule: a grid of rings from the south pole cap, along the cylinder, to the north cap.
void append_capsule(const Vec3& a, const Vec3& b, double radius, int sides, int rings, TriangleSurface& out) {
  Vec3 w = b - a;
  const double length = w.norm();
  w = length > 1e-12 ? Vec3(w / length) : Vec3::UnitY();
  Vec3 u, v;
  perpendicular_frame(w, u, v);
  const int base = static_cast<int>(out.points.size());
  out.points.push_back(a - radius * w);  // south pole
  // Rings: `rings` on the south hemisphere (including the equator at a), the same on the north.
  for (int half = 0; half < 2; ++half) {
    for (int r = 0; r < rings; ++r) {
      const double phi = (half == 0 ? -0.5 * kPi + kPi * 0.5 * (r + 1) / rings : kPi * 0.5 * r / rings);
      const Vec3 centre = half == 0 ? a : b;
      for (int s = 0; s < sides; ++s) {
        const double theta = 2.0 * kPi * s / sides;
        const Vec3 radial = std::cos(theta) * u + std::sin(theta) * v;
        out.points.push_back(centre + radius * (std::cos(phi) * radial + std::sin(phi) * w));
      }
    }
  }
  out.points.push_back(b + radius * w);  // north pole
  const int ring_count = 2 * rings;
  const int south = base, north = base + 1 + ring_count * sides;
  auto at = [&](int ring, int s) { return base + 1 + ring * sides + (s % sides); };
  for (int s = 0; s < sides; ++s) out.triangles.push_back({south, at(0, s + 1), at(0, s)});
  for (int ring = 0; ring + 1 < ring_count; ++ring)
    for (int s = 0; s < sides; ++s) {
      out.triangles.push_back({at(ring, s), at(ring, s + 1), at(ring + 1, s + 1)});
      out.triangles.push_back({at(ring, s), at(ring + 1, s + 1), at(ring + 1, s)});
    }
  for (int s = 0; s < sides; ++s) out.triangles.push_back({north, at(ring_count - 1, s), at(ring_count - 1, s + 1)});
}

void add_field(vtkFieldData* data, const char* name, double value) {
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  data->AddArray(array);
}

}  // namespace

TriangleSurface capsule_surface(const rig::Body& body, const rig::JointFrames& frames, int sides, int rings) {
  TriangleSurface out;
  for (const rig::Segment& s : body.segments)
    append_capsule(rig::segment_start(frames, s), rig::segment_end(frames, s), s.radius, sides, rings, out);
  return out;
}

Status write_vtp(const std::string& path, const TriangleSurface& surface, const FrameFields& fields) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(surface.points.size()));
  for (size_t i = 0; i < surface.points.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), surface.points[i].data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : surface.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(polys);
  vtkFieldData* data = poly->GetFieldData();
  add_field(data, "TimeValue", fields.time);
  add_field(data, "energy", fields.energy);
  add_field(data, "min_clearance", fields.min_clearance);

  // Write beside the target, then rename: a reader never sees half a file.
  const std::string temp = path + ".tmp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(temp.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToBinary();
  if (writer->Write() != 1) {
    std::filesystem::remove(temp);
    return io_error(path + ": could not be written");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) return io_error(path + ": could not be written: " + ec.message());
  return Status::ok();
}

StatusOr<std::pair<TriangleSurface, FrameFields>> read_vtp(const std::string& path) {
  if (!std::filesystem::exists(path)) return Status(StatusCode::kNotFound, path + ": no such file");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (!poly || poly->GetNumberOfPoints() == 0) return invalid_input(path + ": no polydata in the file");
  TriangleSurface surface;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    surface.points.emplace_back(p[0], p[1], p[2]);
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = poly->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
    if (ids->GetNumberOfIds() == 3)
      surface.triangles.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                                   static_cast<int>(ids->GetId(2))});
  FrameFields fields;
  vtkFieldData* data = poly->GetFieldData();
  auto field = [&](const char* name, double& out) {
    if (vtkDataArray* a = data ? data->GetArray(name) : nullptr) out = a->GetTuple1(0);
  };
  field("TimeValue", fields.time);
  field("energy", fields.energy);
  field("min_clearance", fields.min_clearance);
  return std::make_pair(surface, fields);
}

Status write_pvd(const std::string& path, const std::vector<SeriesEntry>& entries) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  char line[512];
  for (const SeriesEntry& e : entries) {
    std::snprintf(line, sizeof line, "    <DataSet timestep=\"%.9g\" group=\"\" part=\"%d\" file=\"%s\"/>\n", e.time,
                  e.part, e.file.c_str());
    xml << line;
  }
  xml << "  </Collection>\n</VTKFile>\n";
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << xml.str();
    if (!out) return io_error(path + ": could not be written");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) return io_error(path + ": could not be written: " + ec.message());
  return Status::ok();
}

}  // namespace untangle::mesh
