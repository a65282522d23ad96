// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSSAOTestingRenderPass.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSSAOTestingRenderPass);

//------------------------------------------------------------------------------
void vtkSSAOTestingRenderPass::PrintSelf(ostream& os, vtkIndent indent)
{
  // every setting, internal ones included, is printed by vtkSSAORenderPass
  this->Superclass::PrintSelf(os, indent);
}
