// Procedural scenes shared by the examples, the benchmark and the tests: nothing is
// downloaded, every scene is generated on the fly and is the same on every machine.
#ifndef SSAOScenes_h
#define SSAOScenes_h

class vtkActor;
class vtkRenderer;

namespace SSAOScenes
{
/// Default scene: a gyroid isosurface (a triply periodic minimal surface, sampled on a
/// 64^3 grid and contoured with flying edges) coloured by height, over a ground plane.
/// Spans about [-3, 3] x [-3, 3] x [0, 6]; the camera is set to a three-quarter view.
void AddGyroidScene(vtkRenderer* ren);

/// A molecule-like cluster of spheres resting on a plane. Spans about [-5, 5]^2 x [0, 3].
void AddSpheresOnPlane(vtkRenderer* ren);

/// A square plane z = 0 of the given half-width, centred at the origin.
vtkActor* AddPlane(vtkRenderer* ren, double halfWidth);

/// A 90 degree concave corner: floor z = 0 for x in [0, size], wall x = 0 for z in [0, size],
/// both for y in [-size/2, size/2].
void AddCorner(vtkRenderer* ren, double size);

/// A three-quarter view of whatever the renderer holds.
void SetThreeQuarterView(vtkRenderer* ren);
}

#endif
