# The committed database files must be exactly what tools/gen_database.cc
# generates (docs/database.md, "Regenerating").
add_test(NAME "database: committed files match the generator"
  COMMAND gen_database --check ${PROJECT_SOURCE_DIR}/data/database)
