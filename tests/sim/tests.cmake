# The shipped §5 example tracks (data/tracks/) must be exactly what
# tools/make_table18_tracks.cc makes from the Table 18 flight
# (docs/general_manoeuvres.md, "Regenerating the tracks").
add_test(NAME "sim: shipped Table 18 tracks match their generator"
  COMMAND make_table18_tracks ${PROJECT_SOURCE_DIR}/data/scenarios/appendix_e.json
    ${CMAKE_BINARY_DIR}/table18_tracks --check ${PROJECT_SOURCE_DIR}/data/tracks)
