# SPDX-License-Identifier: BSD-3-Clause
# The plugin's tests, run by scripts/test-paraview.sh in the ParaView root, on one X display
# (run-paraview-tests.sh starts a single Xvfb, Mesa llvmpipe, for the whole ctest run: Xvfb
# servers started per test or per rank race for display numbers). MPI stays on the machine:
# scripts/mpiexec-local.sh gives Open MPI's shared-memory and loopback transports only.
find_program(VTKSSAO_PVBATCH pvbatch REQUIRED)
find_program(VTKSSAO_PVPYTHON pvpython REQUIRED)
find_program(VTKSSAO_MPIEXEC mpiexec REQUIRED)

set(plugin "$<TARGET_FILE:vtkSSAOParaView>")
set(script "${CMAKE_CURRENT_SOURCE_DIR}/ssao_pvbatch.py")
set(compare "${CMAKE_CURRENT_SOURCE_DIR}/compare_images.py")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(baselines "${CMAKE_CURRENT_SOURCE_DIR}/../../Testing/Data/Baseline/ParaView")
file(MAKE_DIRECTORY "${out}")
set(mpi "${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/mpiexec-local.sh")

# the proxy's defaults and ranges are the pass's
add_test(NAME ParaView-Properties
  COMMAND "${VTKSSAO_PVBATCH}" "${script}" --plugin "${plugin}" --check-properties
          --output "${out}/unused.png")

# every AO property out of range at once: clamped or refused with warnings, the AO still drawn
add_test(NAME ParaView-HostileSettings
  COMMAND "${VTKSSAO_PVBATCH}" "${script}" --plugin "${plugin}" --hostile
          --output "${out}/hostile.png")

# pvbatch, one process: the composited image against its baseline, strictly
add_test(NAME ParaView-Builtin
  COMMAND "${VTKSSAO_PVBATCH}" "${script}" --plugin "${plugin}"
          --output "${out}/TestSSAOParaViewBuiltin.png")
set_tests_properties(ParaView-Builtin PROPERTIES FIXTURES_SETUP builtin)
add_test(NAME ParaView-Builtin-Compare
  COMMAND "${VTKSSAO_PVPYTHON}" "${compare}" same "${out}/TestSSAOParaViewBuiltin.png"
          "${baselines}/TestSSAOParaViewBuiltin.png")
set_tests_properties(ParaView-Builtin-Compare PROPERTIES FIXTURES_REQUIRED builtin)

# pvbatch on 1, 2 and 4 MPI ranks, the source split into one piece per rank: the AO factor
# (AO-only output) after IceT compositing, and, for comparison, computed per rank
foreach (ranks IN ITEMS 1 2 4)
  foreach (placement IN ITEMS Composited PerRank)
    set(extra)
    if (placement STREQUAL "PerRank")
      set(extra --per-rank)
    endif ()
    add_test(NAME ParaView-MPI-${ranks}-${placement}
      COMMAND ${mpi} -n ${ranks} "${VTKSSAO_PVBATCH}" "${script}" --plugin "${plugin}"
              --ao-only ${extra} --output "${out}/mpi-${ranks}-${placement}.png")
    # A run takes 3-9 s. Now and then (seen in about one of 30 runs of these tests, on 2 and
    # on 4 ranks, more often with several views alive) two ranks deadlock: rank 0 in IceT's
    # MPI_Comm_dup inside its render, rank 1 waiting for the next RMI (docs/findings.md). The
    # timeout, over 6 times the slowest run, ends such a run, and run-paraview-tests.sh runs a
    # test that timed out (only those) up to twice more.
    set_tests_properties(ParaView-MPI-${ranks}-${placement} PROPERTIES
      FIXTURES_SETUP mpi-${ranks}-${placement} PROCESSORS ${ranks} TIMEOUT 60)
  endforeach ()
endforeach ()
# N ranks give the AO of one. Tolerance: the mean difference at most 0.001 and at most 1 % of
# the pixels over 2/255. Measured: mean 0.00011, 0.4 % of the pixels over 2/255 (103 over
# 0.05, largest 0.16), on silhouette pixels only: IceT composites over a black background that
# is replaced afterwards, where one process draws over the background directly (the interiors
# are equal). Per-rank AO is far off (next test).
foreach (ranks IN ITEMS 2 4)
  add_test(NAME ParaView-MPI-${ranks}-Equals-1
    COMMAND "${VTKSSAO_PVPYTHON}" "${compare}" same "${out}/mpi-1-Composited.png"
            "${out}/mpi-${ranks}-Composited.png" --max-mean 0.001 --max-fraction 0.01)
  set_tests_properties(ParaView-MPI-${ranks}-Equals-1 PROPERTIES
    FIXTURES_REQUIRED "mpi-1-Composited;mpi-${ranks}-Composited")
endforeach ()
# The comparison bites: AO computed per rank misses the occluders on other ranks, seams along
# the pieces' boundaries (measured on 4 ranks: 5004 pixels over 0.05 against one rank, mean
# 0.0085).
add_test(NAME ParaView-MPI-4-PerRank-Seams
  COMMAND "${VTKSSAO_PVPYTHON}" "${compare}" differ "${out}/mpi-1-PerRank.png"
          "${out}/mpi-4-PerRank.png" --min-pixels 500)
set_tests_properties(ParaView-MPI-4-PerRank-Seams PROPERTIES
  FIXTURES_REQUIRED "mpi-1-PerRank;mpi-4-PerRank")

# client/server: pvserver on localhost, pvpython renders remotely with vtkSSAO. Its own
# baseline: the server composites through IceT even on one process, which differs from the
# builtin image on silhouette pixels only (IceT's background fix-up; measured: 576 pixels over
# 0.05, the interiors equal)
find_program(VTKSSAO_PVSERVER pvserver REQUIRED)
add_test(NAME ParaView-ClientServer
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/client_server.sh" "${VTKSSAO_PVSERVER}"
          "${VTKSSAO_PVPYTHON}" "${script}" "${plugin}"
          "${out}/TestSSAOParaViewClientServer.png")
set_tests_properties(ParaView-ClientServer PROPERTIES FIXTURES_SETUP clientserver)
add_test(NAME ParaView-ClientServer-Compare
  COMMAND "${VTKSSAO_PVPYTHON}" "${compare}" same "${out}/TestSSAOParaViewClientServer.png"
          "${baselines}/TestSSAOParaViewClientServer.png")
set_tests_properties(ParaView-ClientServer-Compare PROPERTIES FIXTURES_REQUIRED clientserver)

# the GUI starts, loads the plugin, shows the scene in the vtkSSAO view, whose properties exist
find_program(VTKSSAO_PARAVIEW paraview REQUIRED)
add_test(NAME ParaView-GUI
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/gui_check.sh" "${VTKSSAO_PARAVIEW}" "${plugin}"
          "${out}/gui-check.txt" "${out}/paraview-gui.png")
# the same with the plugin given on the GUI's command line (--plugins)
add_test(NAME ParaView-GUI-PluginsOption
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/gui_check.sh" "${VTKSSAO_PARAVIEW}" "${plugin}"
          "${out}/gui-check-plugins-option.txt" - --plugins)

# the example of examples/ParaView (the plugin through PV_PLUGIN_PATH, as a user loads it)
add_test(NAME ParaView-Example
  COMMAND "${VTKSSAO_PVPYTHON}"
          "${CMAKE_CURRENT_SOURCE_DIR}/../../examples/ParaView/ssao_screenshot.py"
          --output "${out}/example.png")
set_tests_properties(ParaView-Example PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:vtkSSAOParaView>")
