# f111sim-plot (scripts/) and its package (python/f111plot/). The installed
# script looks for the package at INSTALLED_PACKAGE_DIR relative to itself;
# the copy installed here has that set to where the package goes.
set(F111_PLOT_PYTHON_DIR ${CMAKE_INSTALL_DATADIR}/f111sim/python)
file(RELATIVE_PATH f111_plot_relative_dir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${F111_PLOT_PYTHON_DIR})
# The run plot (f111sim-plot), the §7 study figures (f111sim-plot-study), the turbulence
# study's error spread (f111sim-plot-turbulence) and the tuner's gains against condition
# (f111sim-plot-gains, run by f111sim tune).
foreach(f111_plot_entry f111sim-plot f111sim-plot-study f111sim-plot-turbulence f111sim-plot-gains)
  file(READ ${PROJECT_SOURCE_DIR}/scripts/${f111_plot_entry} f111_plot_script)
  string(REGEX REPLACE "INSTALLED_PACKAGE_DIR = \"[^\"]*\""
    "INSTALLED_PACKAGE_DIR = \"${f111_plot_relative_dir}\"" f111_plot_script "${f111_plot_script}")
  file(WRITE ${PROJECT_BINARY_DIR}/plot/${f111_plot_entry} "${f111_plot_script}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/scripts/${f111_plot_entry})
  install(PROGRAMS ${PROJECT_BINARY_DIR}/plot/${f111_plot_entry}
    DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
install(DIRECTORY python/f111plot DESTINATION ${F111_PLOT_PYTHON_DIR}
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
