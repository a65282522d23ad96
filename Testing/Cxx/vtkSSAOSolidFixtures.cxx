// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSSAOSolidFixtures.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(double radius, double z, double endPhi = 180.0, double dx = 0.0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(dx, 0.0, z);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  sphere->SetEndPhi(endPhi);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(sphere->GetOutput());
  return out;
}

// `pd` without the polygons for which `drop` is true
template <typename Drop>
vtkSmartPointer<vtkPolyData> Without(vtkPolyData* pd, Drop drop)
{
  vtkNew<vtkCellArray> kept;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetNumberOfPolys(); ++c)
  {
    pd->GetCellPoints(c, ids);
    if (!drop(pd, ids.GetPointer()))
    {
      kept->InsertNextCell(ids);
    }
  }
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pd->GetPoints());
  out->GetPointData()->ShallowCopy(pd->GetPointData());
  out->SetPolys(kept);
  return out;
}
}

namespace SSAOSolidFixtures
{
vtkSmartPointer<vtkPolyData> ClosedSphere(double radius, double z)
{
  return Sphere(radius, z);
}

vtkSmartPointer<vtkPolyData> OpenDome(double radius, double z)
{
  // phi from the north pole to the equator
  return Sphere(radius, z, 90.0);
}

vtkSmartPointer<vtkPolyData> SphereWithHole(double radius, double z)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(radius, z);
  // the fan around the south pole: every triangle with a point below 0.95 R under the centre
  return Without(sphere,
    [&](vtkPolyData* pd, vtkIdList* ids)
    {
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        if (pd->GetPoint(ids->GetId(k))[2] < z - 0.95 * radius)
        {
          return true;
        }
      }
      return false;
    });
}

vtkSmartPointer<vtkPolyData> NonManifoldSphere(double radius, double z)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(radius, z);
  vtkNew<vtkIdList> ids;
  sphere->GetCellPoints(sphere->GetNumberOfCells() / 2, ids);
  const vtkIdType centre = sphere->GetPoints()->InsertNextPoint(0.0, 0.0, z);
  const vtkIdType fin[3] = { ids->GetId(0), ids->GetId(1), centre };
  sphere->GetPolys()->InsertNextCell(3, fin);
  sphere->GetPointData()->Initialize(); // the new point has no normal
  return sphere;
}

vtkSmartPointer<vtkPolyData> FlippedTriangleSphere(double radius, double z)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere(radius, z);
  sphere->ReverseCell(sphere->GetNumberOfCells() / 3);
  return sphere;
}

vtkSmartPointer<vtkMultiBlockDataSet> OneOfEach(double radius, double z)
{
  std::vector<vtkSmartPointer<vtkPolyData>> blocks = { ClosedSphere(radius, z),
    OpenDome(radius, z - radius), SphereWithHole(radius, z), NonManifoldSphere(radius, z) };
  vtkSmartPointer<vtkMultiBlockDataSet> composite = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  composite->SetNumberOfBlocks(static_cast<unsigned int>(blocks.size()));
  for (size_t b = 0; b < blocks.size(); ++b)
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(-4.5 + 3.0 * static_cast<double>(b), 0.0, 0.0);
    vtkNew<vtkTransformFilter> move;
    move->SetInputData(blocks[b]);
    move->SetTransform(shift);
    move->Update();
    vtkNew<vtkPolyData> moved;
    moved->DeepCopy(move->GetPolyDataOutput());
    composite->SetBlock(static_cast<unsigned int>(b), moved);
  }
  return composite;
}
}
