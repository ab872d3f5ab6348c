/* Trims the F-111C at M0.7 / 400 ft / 30 000 kg / 26 deg sweep through the
 * C API, flies it under a host-written pilot (a 1 s lateral-stick pulse),
 * checks a snapshot written to bytes and read back replays the flight bit
 * for bit, commands a level turn given as JSON, and shows the error path.
 * Exits non-zero when any check fails.
 *   c_trim_and_fly [data_dir]
 */
#include <f111sim.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef F111SIM_DATA_DIR
#define F111SIM_DATA_DIR ""
#endif

static int failures = 0;

/* Prints the call's result; a failed call counts and its last error shows. */
static int ok(int result, const char* what) {
  if (result != F111SIM_OK) {
    fprintf(stderr, "FAILED: %s: %s: %s\n", what, f111sim_result_name(result),
            f111sim_last_error());
    ++failures;
  }
  return result == F111SIM_OK;
}

static void expect(int condition, const char* what) {
  printf("%s: %s\n", condition ? "ok" : "FAILED", what);
  if (!condition) ++failures;
}

static double column(const f111sim_flight* flight, const char* name) {
  double value = NAN;
  ok(f111sim_flight_column_by_name(flight, name, &value), name);
  return value;
}

int main(int argc, char** argv) {
  const char* data_dir = argc > 1 ? argv[1] : F111SIM_DATA_DIR;
  f111sim_database* database = NULL;
  f111sim_trim_condition condition;
  f111sim_trim_result* trim = NULL;
  f111sim_flight* flight = NULL;
  f111sim_controls trimmed, pilot;
  f111sim_snapshot* snapshot = NULL;
  f111sim_snapshot* restored = NULL;
  unsigned char* bytes = NULL;
  size_t size = 0;
  double first[64], second[64], max_bank_deg = 0.0, worst_altitude_ft = 0.0, value = 0.0;
  size_t i, index = 0, states = f111sim_state_count();
  int status = F111SIM_FLYING, k;

  printf("f111sim C API %s (header %s), ABI %d\n", f111sim_version(), F111SIM_C_VERSION_STRING,
         f111sim_abi_version());
  expect(f111sim_abi_version() == F111SIM_C_ABI_VERSION, "the library's ABI is the header's");

  if (!ok(f111sim_database_load(data_dir, "windtunnel", &database), "loading the database")) {
    return 1;
  }
  f111sim_trim_condition_init(&condition);
  condition.mass_kg = 30000.0;
  condition.sweep_deg = 26.0;
  condition.mach = 0.7;
  condition.altitude_ft = 400.0;
  if (!ok(f111sim_trim(database, &condition, &trim), "trimming")) return 1;
  fputs(f111sim_trim_report(trim), stdout);
  ok(f111sim_trim_controls(trim, &trimmed), "the trim's controls");
  if (!ok(f111sim_flight_from_trim(trim, NULL, &flight), "starting the flight")) return 1;

  /* 2 s at the trim's controls: level flight at 400 ft. */
  ok(f111sim_flight_step_pilot(flight, &trimmed, 120, &status), "2 s at the trim");
  worst_altitude_ft = fabs(column(flight, "h_ft") - 400.0);
  expect(status == F111SIM_FLYING && worst_altitude_ft < 1.0, "level at 400 ft after 2 s");

  /* A 1 s lateral-stick pulse, then 1 s with the stick back. */
  pilot = trimmed;
  pilot.stick_lat = trimmed.stick_lat + 0.15;
  for (k = 0; k < 120; ++k) {
    ok(f111sim_flight_step_pilot(flight, k < 60 ? &pilot : &trimmed, 1, &status), "a pilot step");
    if (fabs(column(flight, "phi_deg")) > max_bank_deg)
      max_bank_deg = fabs(column(flight, "phi_deg"));
  }
  printf("largest bank after the pulse: %.2f deg\n", max_bank_deg);
  expect(max_bank_deg > 5.0, "a 1 s lateral-stick pulse rolls more than 5 deg");

  /* A snapshot through bytes: the flight replayed from it is bit for bit
   * the same. */
  ok(f111sim_flight_get_snapshot(flight, &snapshot), "a snapshot");
  ok(f111sim_snapshot_serialize(snapshot, NULL, 0, &size), "the snapshot's size");
  bytes = (unsigned char*)malloc(size);
  ok(f111sim_snapshot_serialize(snapshot, bytes, size, &size), "writing the snapshot");
  ok(f111sim_flight_step_pilot(flight, &trimmed, 60, &status), "1 s on");
  ok(f111sim_flight_state(flight, first, 64), "the state");
  ok(f111sim_snapshot_deserialize(flight, bytes, size, &restored), "reading the snapshot");
  ok(f111sim_flight_set_snapshot(flight, restored), "restoring it");
  ok(f111sim_flight_step_pilot(flight, &trimmed, 60, &status), "the same 1 s again");
  ok(f111sim_flight_state(flight, second, 64), "the state again");
  expect(memcmp(first, second, states * sizeof(double)) == 0,
         "a snapshot through bytes replays the flight bit for bit");
  printf("snapshot: %lu bytes, %lu states\n", (unsigned long)size, (unsigned long)states);

  /* Every all.csv column by index. */
  for (i = 0; i < f111sim_column_count(); ++i) {
    ok(f111sim_flight_column(flight, i, &value), f111sim_column_name(i));
  }
  ok(f111sim_column_index("h_ft", &index), "the index of h_ft");
  printf("%lu all.csv columns; h_ft is column %lu\n", (unsigned long)f111sim_column_count(),
         (unsigned long)index);

  /* A manoeuvre on command, given as a scenario's manoeuvre entry. */
  ok(f111sim_flight_command_json(
         flight,
         "{\"type\": \"level_turn\", \"direction\": \"right\", \"termination\": "
         "\"heading_change\", \"heading_change_deg\": 30, \"specification\": \"normal_accel\","
         " \"normal_accel_g\": 2, \"delay_s\": 1, \"duration_s\": 15}",
         1, &status),
     "commanding a level turn");
  ok(f111sim_flight_advance_to(flight, 20.0, &status), "flying the turn");
  printf("after the turn: t %.2f s, bank %.1f deg, heading %.1f deg, %s\n", column(flight, "t_s"),
         column(flight, "phi_deg"), column(flight, "heading_deg"),
         f111sim_flight_status_name(status));
  expect(status == F111SIM_FLYING && column(flight, "heading_deg") > 20.0,
         "the level turn turned right");

  /* Errors are codes with a message, never a crash. */
  expect(f111sim_flight_column_by_name(flight, "no_such_column", &value) ==
             F111SIM_ERROR_INVALID_ARGUMENT,
         "an unknown column is F111SIM_ERROR_INVALID_ARGUMENT");
  printf("  (%s)\n", f111sim_last_error());
  expect(f111sim_flight_command_json(flight, "{\"type\": \"loop\"}", 1, &status) ==
             F111SIM_ERROR_INPUT,
         "an unknown manoeuvre type is F111SIM_ERROR_INPUT");
  printf("  (%s)\n", f111sim_last_error());
  expect(f111sim_flight_step(NULL, 1, &status) == F111SIM_ERROR_INVALID_ARGUMENT,
         "a NULL flight is F111SIM_ERROR_INVALID_ARGUMENT");

  free(bytes);
  f111sim_snapshot_free(restored);
  f111sim_snapshot_free(snapshot);
  f111sim_flight_free(flight);
  f111sim_trim_free(trim);
  f111sim_database_free(database);
  if (failures > 0) {
    fprintf(stderr, "%d checks failed\n", failures);
    return 1;
  }
  puts("all checks passed");
  return 0;
}
