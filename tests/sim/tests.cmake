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
