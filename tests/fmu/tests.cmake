# The FMU (docs/fmu.md) imported as a tool would, from an installed and
# moved prefix with the trees hidden: modelDescription.xml against the
# standard's rules, trim and altitude hold, a roll under a stick pulse, the
# trajectory against f111sim.Flight, FMU states in memory and serialized,
# the error paths (installed_fmu.sh, check_fmu.py, fmi_importer.py).
if(NOT TARGET f111sim_fmu_archive OR NOT TARGET _f111sim)
  return()
endif()
add_test(NAME "fmu: the installed, moved FMU imported by an FMI 2.0 importer in Python"
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/installed_fmu.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${F111_PYTHON_EXECUTABLE} ${F111_PYTHON_INSTALL_DIR})
set_tests_properties("fmu: the installed, moved FMU imported by an FMI 2.0 importer in Python"
  PROPERTIES TIMEOUT 300)
