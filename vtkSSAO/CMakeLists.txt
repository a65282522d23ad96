set(classes
  vtkSSAORenderPass)

# Shaders live in .glsl files and are encoded into C++ strings at build time.
set(shaders
  vtkSSAOBlurFS
  vtkSSAOCommon
  vtkSSAOCompositeFS
  vtkSSAODenoise
  vtkSSAODenoiseColumnFS
  vtkSSAOGBufferFS
  vtkSSAOGBufferViewZFS
  vtkSSAOHorizonFS
  vtkSSAOOcclusionFS
  vtkSSAOOutput
  vtkSSAOResolveFS
  vtkSSAOViewSpace)

set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shaders)
  vtk_encode_string(
    INPUT         "${shader}.glsl"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  list(APPEND shader_headers "${shader_header}")
endforeach ()

vtk_module_add_module(vtkSSAO::vtkSSAO
  CLASSES ${classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})

vtk_module_link(vtkSSAO::vtkSSAO
  PRIVATE
    glm::glm)

if (VTKSSAO_WRAP_PYTHON)
  vtk_module_add_python_package(vtkSSAO::vtkSSAO
    PACKAGE "vtkssao"
    FILES   "vtkssao/__init__.py"
            "vtkssao/render.py"
            "vtkssao/scenes.py"
            "vtkssao/simple.py"
            "vtkssao/viewer.py")
endif ()
