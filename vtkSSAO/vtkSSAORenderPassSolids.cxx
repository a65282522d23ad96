// SPDX-License-Identifier: BSD-3-Clause
// vtkSSAORenderPassSolids.cxx: what vtkSSAORenderPass assumes behind the visible surfaces.
// Each prop's depth of solid (from vtkSSAOSurfaceClassifier's verdict on its data, or the
// SOLID() key), the second, depth-only draw of the deep solids' hidden sides that measures
// where each solid ends behind a pixel (BackFaceDepth), which solids may have more solid
// behind them (overlapping bounds), and the culling of the sides that can never show.
#include "vtkSSAORenderPass.h"
#include "vtkSSAORenderPassInternals.h"
#include "vtkSSAOSharedConstants.h"

#include "vtkActor.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkMapper.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkSSAOCompat.h" // for VTKSSAO_GL_HEADER
#include "vtkSSAOSurfaceClassifier.h"
#include VTKSSAO_GL_HEADER

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

//------------------------------------------------------------------------------
// BackFaceDepth: the opaque props drawn again, with the same mapper shaders, into the hidden
// sides' target. Only the deep solids draw there (SetShaderParameters), with their visible
// side culled: the depth test keeps the nearest hidden-side fragment at each pixel, which is
// where the solid under the visible surface ends (a ray from outside a closed solid meets its
// sides alternately, the visible one first). Every other prop draws nothing (both sides
// culled, no colour, no depth). The camera and lights are those the delegate set up for the
// G-buffer.
void vtkSSAORenderPass::RenderHiddenSides(const vtkRenderState* s)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLState* ostate = in.Context->GetState();
  vtkSSAOBeginSecondDraw(ostate, in.BackFacesFBO, in.Frame.Width, in.Frame.Height,
    static_cast<float>(-SSAO_NO_HIDDEN_SIDE));
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  // a mapper without the pass's hooks writes no colour here
  GLenum none = GL_NONE;
  ostate->vtkglDrawBuffers(1, &none);

  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  GLint cullMode = GL_BACK;
  glGetIntegerv(GL_CULL_FACE_MODE, &cullMode);
  // An actor whose polydata mapper draws no deep solid would draw nothing here: left out (its
  // vertices not processed again). Other props stay: their helper mappers (glyphs) may.
  std::vector<vtkProp*> props;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    vtkMapper* mapper = vtkSSAOActorPolyDataMapper(prop);
    if (!mapper || this->RecordedSide(mapper, prop) != 0)
    {
      props.push_back(prop);
    }
  }
  this->FindOverlappingSolids(props.data(), static_cast<int>(props.size()));
  vtkRenderState hiddenState(s->GetRenderer());
  hiddenState.SetPropArrayAndCount(props.data(), static_cast<int>(props.size()));
  hiddenState.SetFrameBuffer(in.BackFacesFBO);
  this->PreRender(&hiddenState);
  in.RenderingHiddenSides = true;
  in.BackLayerOpaque->Render(&hiddenState);
  in.RenderingHiddenSides = false;
  this->PostRender(&hiddenState);
  ostate->vtkglCullFace(static_cast<unsigned int>(cullMode));
  ostate->vtkglDepthMask(GL_TRUE);
  // blending of draw buffer 2 back in line with the state VTK tracks for GL_BLEND
  if (ostate->GetEnumState(GL_BLEND))
  {
    vtkSSAOSetBlending(2, 2, true);
  }
  ostate->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
// BackFaceDepth: which props of the hidden sides' draw may have more solid behind their
// nearest hidden side (vtkInternals::OverlappingSolids): a solid whose own pieces overlap
// (the classifier's answer), and any two whose bounds overlap (atoms of a molecule drawn as
// several actors), found by sorting the bounds along x and sweeping.
void vtkSSAORenderPass::FindOverlappingSolids(vtkProp** props, int count)
{
  vtkInternals& in = *this->Internals;
  in.OverlappingSolids.clear();
  std::vector<std::pair<vtkProp*, const double*>> boxes;
  for (int i = 0; i < count; ++i)
  {
    vtkProp* prop = props[i];
    vtkMapper* mapper = vtkSSAOActorPolyDataMapper(prop);
    bool overlapping = true;
    if (mapper)
    {
      in.SolidDepth(mapper, prop, this->SolidDetection, nullptr, &overlapping);
    }
    const double* b = prop->GetBounds();
    if (overlapping || !b || !(b[0] <= b[1]) || !(b[2] <= b[3]) || !(b[4] <= b[5]))
    {
      in.OverlappingSolids.insert(prop);
    }
    else
    {
      boxes.emplace_back(prop, b);
    }
  }
  std::sort(boxes.begin(), boxes.end(),
    [](const std::pair<vtkProp*, const double*>& x, const std::pair<vtkProp*, const double*>& y)
    { return x.second[0] < y.second[0]; });
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    const double* a = boxes[i].second;
    for (std::size_t j = i + 1; j < boxes.size() && boxes[j].second[0] <= a[1]; ++j)
    {
      const double* b = boxes[j].second;
      if (b[2] <= a[3] && a[2] <= b[3] && b[4] <= a[5] && a[4] <= b[5])
      {
        in.OverlappingSolids.insert(boxes[i].first);
        in.OverlappingSolids.insert(boxes[j].first);
      }
    }
  }
}

//------------------------------------------------------------------------------
int vtkSSAORenderPass::GetSolidClassificationCount() const
{
  return this->Internals->SolidClassifications;
}

//------------------------------------------------------------------------------
double vtkSSAORenderPass::vtkInternals::SolidDepth(
  vtkAbstractMapper* mapper, vtkProp* prop, bool detect, int* hiddenFacing, bool* overlapping)
{
  const double unlimited = std::numeric_limits<double>::infinity();
  int facingDummy = 0;
  int& facing = hiddenFacing ? *hiddenFacing : facingDummy;
  facing = 0;
  bool overlappingDummy = false;
  bool& overlaps = overlapping ? *overlapping : overlappingDummy;
  overlaps = true;
  // a matrix that mirrors (negative determinant) turns the winding seen on screen round
  vtkProp3D* prop3D = vtkProp3D::SafeDownCast(prop);
  const double determinant = prop3D ? prop3D->GetMatrix()->Determinant() : 1.0;
  const int mirrored = determinant < 0.0 ? -1 : 1;
  vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
  if (keys && keys->Has(vtkSSAORenderPass::SOLID()))
  {
    // (a keyed solid is taken as wound the VTK way, outward)
    const bool solid = keys->Get(vtkSSAORenderPass::SOLID()) != 0;
    facing = solid ? mirrored : 0;
    overlaps = false; // declared one closed solid: it ends at its nearest hidden side
    return solid ? unlimited : 0.0;
  }
  if (!detect)
  {
    facing = mirrored;
    return unlimited;
  }
  // surfaces only: wireframe and points show no solid
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  if (actor && actor->GetProperty()->GetRepresentation() != VTK_SURFACE)
  {
    return 0.0;
  }
  // the prop's own dataset: a composite mapper's whole input (its helpers, which draw the
  // blocks, have none), else what this polydata mapper draws
  vtkDataObject* data = nullptr;
  if (actor && actor->GetMapper() &&
    vtkCompositeDataSet::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0)))
  {
    data = actor->GetMapper()->GetInputDataObject(0, 0);
  }
  else if (vtkOpenGLPolyDataMapper* polyMapper = vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    data = polyMapper->GetInputDataObject(0, 0);
  }
  if (!data)
  {
    return 0.0;
  }
  SolidEntry& entry = this->Solids[data];
  if (entry.Data.GetPointer() != data || entry.MTime != data->GetMTime())
  {
    if (this->Solids.size() > 1024)
    {
      // forget datasets that no longer exist (the map is keyed by address)
      for (auto it = this->Solids.begin(); it != this->Solids.end();)
      {
        it = it->second.Data.GetPointer() || it->first == data ? std::next(it)
                                                               : this->Solids.erase(it);
      }
    }
    vtkNew<vtkSSAOSurfaceClassifier> classifier;
    entry.Solid = classifier->Classify(data);
    entry.Thickness = classifier->GetThickness();
    entry.Orientation = classifier->GetOrientation();
    entry.Overlapping = classifier->GetOverlapping();
    entry.Data = data;
    entry.MTime = data->GetMTime();
    ++this->SolidClassifications;
  }
  if (!entry.Solid)
  {
    return 0.0;
  }
  // data units to view (= world) units: the prop's matrix scales by the cube root of its
  // determinant on average
  const double scale = prop3D ? std::cbrt(std::fabs(determinant)) : 1.0;
  facing = entry.Orientation * mirrored;
  overlaps = entry.Overlapping;
  const double depth = entry.Thickness * scale;
  return std::isfinite(depth) && depth > 0.0 ? depth : 0.0;
}

//------------------------------------------------------------------------------
// BackFaceDepth: which side of the prop's polygons records its depth in the G-buffer's draw
// (vtkInternals::SolidDepth's hidden facing): only solids at least as deep as the slabs
// (HorizonThickness R); thinner ones keep the thin-solid rule, which reads their estimated
// walls, and shells have no hidden side. 0: none.
int vtkSSAORenderPass::RecordedSide(vtkAbstractMapper* mapper, vtkProp* prop)
{
  vtkInternals& in = *this->Internals;
  if (this->Method != Horizon || !(this->HorizonThickness > 0.0))
  {
    return 0;
  }
  int facing = 0;
  const double depth = in.SolidDepth(mapper, prop, this->SolidDetection, &facing);
  const double thickness = this->HorizonThickness * in.Frame.Radius;
  return depth > 0.0 && depth >= thickness ? facing : 0;
}

//------------------------------------------------------------------------------
// BackFaceDepth, in the hidden sides' draw, for the draw about to be made (the prop's own
// culling and depth mask were set before its mapper's shader parameters): a deep solid
// writes its view z (output 2) with its visible side culled; anything else draws nothing.
void vtkSSAORenderPass::SetHiddenSideState(int side)
{
  vtkOpenGLState* ostate = this->Internals->Context->GetState();
  ostate->vtkglEnable(GL_CULL_FACE);
  if (side != 0)
  {
    GLenum buffers[3] = { GL_NONE, GL_NONE, GL_COLOR_ATTACHMENT0 };
    ostate->vtkglDrawBuffers(3, buffers);
    vtkSSAOSetBlending(2, 2, false);
    ostate->vtkglDepthMask(GL_TRUE);
    // side 1: the hidden side is back-facing, so the front faces go
    ostate->vtkglCullFace(side > 0 ? GL_FRONT : GL_BACK);
  }
  else
  {
    GLenum none = GL_NONE;
    ostate->vtkglDrawBuffers(1, &none);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglCullFace(GL_FRONT_AND_BACK);
  }
}

//------------------------------------------------------------------------------
// BackFaceDepth: whether a solid's hidden side cannot be seen in this frame, so that the
// G-buffer draw may cull it. A ray from an eye outside a
// closed, consistently wound surface crosses it first where it enters it (its visible side).
// The eye is outside when the prop's bounds lie wholly beyond the near plane, which also
// keeps that plane from cutting the surface open; clipping planes could cut it open too.
bool vtkSSAORenderPass::HiddenSideNeverShows(vtkAbstractMapper* mapper, vtkProp* prop) const
{
  const vtkInternals& in = *this->Internals;
  if (!prop || (mapper && mapper->GetNumberOfClippingPlanes() > 0))
  {
    return false;
  }
  const double* b = prop->GetBounds();
  if (!b || !(b[0] <= b[1]) || !(b[2] <= b[3]) || !(b[4] <= b[5]))
  {
    return false;
  }
  // view z of each corner against the near plane's (the projection's z = -near): clip z / w
  // at the corner must lie inside (-1, 1], i.e. beyond the near plane, with a margin
  const glm::dmat4 viewProjection = in.Frame.ProjectionD * in.Frame.ViewD;
  for (int i = 0; i < 8; ++i)
  {
    const glm::dvec4 corner(b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)], 1.0);
    const glm::dvec4 clip = viewProjection * corner;
    if (!(clip.w > 0.0) || !(clip.z > -clip.w * (1.0 - 1e-6)))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Which side of the prop's polygons the G-buffer draw may cull (1 back faces, -1 front
// faces, 0 none): the hidden side of a solid the classifier found closed and consistently
// wound (not one the SOLID() key or SolidDetection off only declares solid), where it can
// never show (HiddenSideNeverShows) and the prop's property culls neither side itself. The
// image is the same; the rasteriser skips the hidden side's fragments, which otherwise are
// shaded wherever they are drawn before the visible side in front of them.
int vtkSSAORenderPass::CulledSide(vtkAbstractMapper* mapper, vtkProp* prop)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkInformation* keys = prop ? prop->GetPropertyKeys() : nullptr;
  if (!actor || (keys && keys->Has(vtkSSAORenderPass::SOLID())) ||
    actor->GetProperty()->GetBackfaceCulling() || actor->GetProperty()->GetFrontfaceCulling())
  {
    return 0;
  }
  int facing = 0;
  const double depth = this->Internals->SolidDepth(mapper, prop, true, &facing);
  return depth > 0.0 && facing != 0 && this->HiddenSideNeverShows(mapper, prop) ? facing : 0;
}
