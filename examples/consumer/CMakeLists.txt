# SPDX-License-Identifier: BSD-3-Clause
# A separate project that uses an installed vtkSSAO, as a user's project would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<vtkSSAO install prefix>
cmake_minimum_required(VERSION 3.12)
# C as well: Debian's VTK exports VTK::mpi, which needs MPI::MPI_C.
project(vtkSSAOConsumer LANGUAGES C CXX)

find_package(vtkSSAO REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources IOImage InteractionStyle RenderingOpenGL2)

add_executable(ssao_consumer ssao_consumer.cxx)
target_link_libraries(ssao_consumer PRIVATE vtkSSAO::vtkSSAO ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS ssao_consumer MODULES ${VTK_LIBRARIES})
