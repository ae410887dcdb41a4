// VTK pipeline: vtkSampleFunction -> vtkFlyingEdges3D -> vtkPolyDataConnectivityFilter ->
// vtkWindowedSincPolyDataFilter -> vtkQuadricDecimation -> vtkCleanPolyData -> vtkTriangleFilter.
#include "mesh/body_surface.h"

#include <algorithm>
#include <cmath>

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdList.h>
#include <vtkImplicitFunction.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkQuadricDecimation.h>
#include <vtkSampleFunction.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

namespace untangle::mesh {

namespace {

double segment_distance(const Capsule& c, const Vec3& p) {
  const Vec3 d = c.b - c.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - c.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (c.a + t * d)).norm();
}

// Polynomial smooth minimum: equals min(a, b) once they differ by more than k, and rounds the
// crease where two capsules meet into a fillet about k wide.
double smooth_min(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

// The field as a VTK implicit function, so that vtkSampleFunction can sample it. Evaluation is
// read-only, so VTK may call it from several threads.
class CapsuleField : public vtkImplicitFunction {
 public:
  static CapsuleField* New();
  vtkTypeMacro(CapsuleField, vtkImplicitFunction)
  using vtkImplicitFunction::EvaluateFunction;
  using vtkImplicitFunction::EvaluateGradient;
  double EvaluateFunction(double x[3]) override { return capsule_field(*capsules_, blend_, Vec3(x[0], x[1], x[2])); }
  void EvaluateGradient(double x[3], double g[3]) override {
    const double h = 1e-4;
    for (int a = 0; a < 3; ++a) {
      double lo[3] = {x[0], x[1], x[2]}, hi[3] = {x[0], x[1], x[2]};
      lo[a] -= h;
      hi[a] += h;
      g[a] = (EvaluateFunction(hi) - EvaluateFunction(lo)) / (2 * h);
    }
  }
  void set(const std::vector<Capsule>* capsules, double blend) {
    capsules_ = capsules;
    blend_ = blend;
  }

 private:
  const std::vector<Capsule>* capsules_ = nullptr;
  double blend_ = 0.03;
};
vtkStandardNewMacro(CapsuleField);

}  // namespace

double capsule_field(const std::vector<Capsule>& capsules, double blend, const Vec3& p) {
  double f = 1e9;
  for (const Capsule& c : capsules) f = smooth_min(f, segment_distance(c, p) - c.radius, blend);
  return f;
}

SurfaceMesh capsule_surface(const std::vector<Capsule>& capsules, const SurfaceOptions& o) {
  SurfaceMesh out;
  if (capsules.empty()) return out;
  Vec3 lo = capsules[0].a, hi = capsules[0].a;
  for (const Capsule& c : capsules)
    for (const Vec3& e : {c.a, c.b}) {
      lo = lo.cwiseMin(e - Vec3::Constant(c.radius));
      hi = hi.cwiseMax(e + Vec3::Constant(c.radius));
    }
  // A margin of a few voxels keeps the surface off the grid boundary, so it closes.
  lo -= Vec3::Constant(3 * o.voxel + o.blend);
  hi += Vec3::Constant(3 * o.voxel + o.blend);
  int dims[3];
  for (int a = 0; a < 3; ++a) dims[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / o.voxel)) + 1;

  vtkNew<CapsuleField> field;
  field->set(&capsules, o.blend);
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(field);
  sample->SetModelBounds(lo.x(), lo.x() + (dims[0] - 1) * o.voxel, lo.y(), lo.y() + (dims[1] - 1) * o.voxel, lo.z(),
                         lo.z() + (dims[2] - 1) * o.voxel);
  sample->SetSampleDimensions(dims);
  sample->ComputeNormalsOff();
  sample->SetOutputScalarTypeToDouble();

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(sample->GetOutputPort());
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();

  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputConnection(contour->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();

  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(largest->GetOutputPort());
  smooth->SetNumberOfIterations(o.smoothing_iterations);
  smooth->SetPassBand(o.pass_band);
  smooth->NormalizeCoordinatesOn();  // the pass band then does not depend on the body's size
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOn();
  smooth->Update();

  const vtkIdType before = smooth->GetOutput()->GetNumberOfPolys();
  out.contour_triangles = static_cast<int>(before);
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->SetTargetReduction(before > o.target_triangles ? 1.0 - double(o.target_triangles) / double(before) : 0.0);
  decimate->VolumePreservationOn();  // keeps limbs from thinning as triangles go

  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(decimate->GetOutputPort());
  clean->PointMergingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();

  vtkPolyData* poly = triangles->GetOutput();
  out.points.resize(poly->GetNumberOfPoints());
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    out.points[i] = Vec3(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> ids;
  polys->InitTraversal();
  while (polys->GetNextCell(ids)) {
    if (ids->GetNumberOfIds() != 3) continue;
    out.triangles.push_back({static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(1)),
                             static_cast<int>(ids->GetId(2))});
  }
  // The field is negative inside, and the contour's winding follows its gradient: the triangles
  // come out facing inward. glTF wants counter-clockwise from outside, so flip them when the
  // enclosed volume says they face in.
  double volume = 0.0;
  for (const auto& t : out.triangles) volume += out.points[t[0]].dot(out.points[t[1]].cross(out.points[t[2]]));
  if (volume < 0.0)
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

}  // namespace untangle::mesh
