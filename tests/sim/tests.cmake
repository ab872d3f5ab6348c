# The shipped §5 example tracks (data/tracks/) must be exactly what
# tools/make_table18_tracks.cc makes from the Table 18 flight
# (docs/general_manoeuvres.md, "Regenerating the tracks").
add_test(NAME "sim: shipped Table 18 tracks match their generator"
  COMMAND make_table18_tracks ${PROJECT_SOURCE_DIR}/data/scenarios/appendix_e.json
    ${CMAKE_BINARY_DIR}/table18_tracks --check ${PROJECT_SOURCE_DIR}/data/tracks)

# How `f111sim run` reports the flight's outcomes (tests/sim/cli_flight_test.sh).
if(TARGET f111sim_app)
  foreach(cli_case rate_below_rk4_bound manoeuvre_rejected_mid_flight ground_contact
      duration_too_long)
    add_test(NAME "sim: run ${cli_case}"
      COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli_flight_test.sh $<TARGET_FILE:f111sim_app>
        ${cli_case})
  endforeach()
endif()

# The README's host snippet ("A host steps the flight itself ..."), compiled
# as written into test_sim (tests/sim/readme_snippet_test.cc) so that the
# README cannot promise what the library does not do.
set(f111_readme ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f111_readme})
file(READ ${f111_readme} f111_readme_text)
string(REGEX MATCH "A host steps the flight itself with `f111::Flight`[^\n]*\n\n```cpp\n([^`]*)```"
  f111_readme_match "${f111_readme_text}")
if(NOT f111_readme_match)
  message(FATAL_ERROR "${f111_readme}: the C++ block after \"A host steps the flight itself with "
    "`f111::Flight`\" is missing (tests/sim/readme_snippet_test.cc compiles it)")
endif()
set(f111_snippet_dir ${CMAKE_BINARY_DIR}/generated/readme)
file(WRITE ${f111_snippet_dir}/readme_host_snippet.inc.new "${CMAKE_MATCH_1}")
configure_file(${f111_snippet_dir}/readme_host_snippet.inc.new
  ${f111_snippet_dir}/readme_host_snippet.inc COPYONLY)
target_include_directories(test_sim PRIVATE ${f111_snippet_dir})
