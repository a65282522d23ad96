// SPDX-License-Identifier: BSD-3-Clause
// Meshes for the solid/shell tests (TestSSAOSurfaceClassifier, TestSSAORenderPassSolids):
// one of each kind the rule must tell apart.
#ifndef vtkSSAOSolidFixtures_h
#define vtkSSAOSolidFixtures_h

#include "vtkSSAOCompat.h" // for VTK_ABI_NAMESPACE_BEGIN
#include "vtkSmartPointer.h"

VTK_ABI_NAMESPACE_BEGIN
class vtkMultiBlockDataSet;
class vtkPolyData;
VTK_ABI_NAMESPACE_END

namespace SSAOSolidFixtures
{
/// A closed, consistently oriented UV sphere of radius `radius` centred at `z` above the
/// origin (32 x 16).
vtkSmartPointer<vtkPolyData> ClosedSphere(double radius = 1.0, double z = 1.0);
/// An open mesh: the upper half of that sphere (a dome), open along its equator.
vtkSmartPointer<vtkPolyData> OpenDome(double radius = 1.0, double z = 1.0);
/// The closed sphere with a hole: the triangles around its south pole removed.
vtkSmartPointer<vtkPolyData> SphereWithHole(double radius = 1.0, double z = 1.0);
/// The closed sphere plus a fin: a triangle from one of its edges to its centre, so that edge
/// has three polygons (non-manifold).
vtkSmartPointer<vtkPolyData> NonManifoldSphere(double radius = 1.0, double z = 1.0);
/// The closed sphere with one triangle wound the other way round (inconsistent orientation).
vtkSmartPointer<vtkPolyData> FlippedTriangleSphere(double radius = 1.0, double z = 1.0);
/// A composite dataset holding one of each: closed, open (its rim at z - radius), hole,
/// non-manifold, side by side (x = -4.5, -1.5, 1.5, 4.5).
vtkSmartPointer<vtkMultiBlockDataSet> OneOfEach(double radius = 1.0, double z = 1.0);
}

#endif
