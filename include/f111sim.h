/*
 * f111sim C API: the F-111C flight dynamics library (after DSTO-RR-0129)
 * behind a stable C ABI, for hosts that cannot take a C++ one (FMUs,
 * Simulink S-functions, Python/Julia/Fortran, game engines).
 *
 * C99; no C++ type crosses it. The rules (docs/c_api.md):
 *   - Every function returns an f111sim_result (F111SIM_OK = 0) unless it
 *     is a pure lookup documented otherwise; on an error the thread's
 *     f111sim_last_error() says why, naming the argument and the value.
 *   - No exception ever leaves a function: each one catches everything.
 *   - Handles are opaque and owned by the caller, freed with their _free
 *     function (which accepts NULL). A handle is used by one thread at a
 *     time; a database and a trim are read-only after creation and may be
 *     shared by any number of threads and flights.
 *   - Strings returned are owned by the library and stay valid until the
 *     handle that returned them changes or is freed (the last error: until
 *     the next call on the same thread).
 *   - Units are SI and radians unless the name says otherwise (the trim
 *     condition speaks the CLI's feet and degrees).
 *   - Structs that may grow begin with struct_size; fill it from the
 *     matching _init function so a newer library can tell which fields an
 *     older program knows.
 */
#ifndef F111SIM_H
#define F111SIM_H

#include <stddef.h>
#include <stdint.h>

/* The library version these declarations belong to (checked against the
 * build's version when the library is compiled). */
#define F111SIM_C_VERSION_MAJOR 0
#define F111SIM_C_VERSION_MINOR 1
#define F111SIM_C_VERSION_PATCH 0
#define F111SIM_C_VERSION_STRING "0.1.0"
/* major * 10000 + minor * 100 + patch */
#define F111SIM_C_VERSION_NUMBER \
  (F111SIM_C_VERSION_MAJOR * 10000 + F111SIM_C_VERSION_MINOR * 100 + F111SIM_C_VERSION_PATCH)
/* Raised whenever a change breaks programs built against an older header
 * (docs/c_api.md, "ABI policy"); additions keep it. */
#define F111SIM_C_ABI_VERSION 1

#if defined(_WIN32)
#define F111SIM_API
#elif defined(__GNUC__)
#define F111SIM_API __attribute__((visibility("default")))
#else
#define F111SIM_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* What a call did. Values are fixed; new ones may be appended. */
typedef enum f111sim_result {
  F111SIM_OK = 0,
  F111SIM_ERROR_INVALID_ARGUMENT = 1, /* a NULL handle, a value out of range, an unknown name */
  F111SIM_ERROR_INPUT = 2,            /* a file, variant or JSON the library refused */
  F111SIM_ERROR_TRIM_FAILED = 3,      /* no equilibrium at the condition (the trim says why) */
  F111SIM_ERROR_BUFFER_TOO_SMALL = 4, /* *size says how much is needed */
  F111SIM_ERROR_UNSUPPORTED = 5,      /* the operation cannot be done in this state */
  F111SIM_ERROR_OUT_OF_MEMORY = 6,
  F111SIM_ERROR_INTERNAL = 7 /* a defect: please report the message */
} f111sim_result;

/* How a flight stands (f111::FlightStatus). Everything but FLYING ends it;
 * a failure latches until the flight is restored from a snapshot. */
typedef enum f111sim_flight_status {
  F111SIM_FLYING = 0,
  F111SIM_COMPLETED = 1, /* a scenario's manoeuvres are all flown */
  F111SIM_TRIM_FAILED = 2,
  F111SIM_MANOEUVRE_REJECTED = 3,
  F111SIM_GROUND_CONTACT = 4,
  F111SIM_DIVERGED = 5,
  F111SIM_LEFT_DATABASE = 6,
  F111SIM_FUEL_EXHAUSTED = 7,
  F111SIM_INTERRUPTED = 8
} f111sim_flight_status;

/* How a trim ended (f111::TrimStatus). */
typedef enum f111sim_trim_status {
  F111SIM_TRIM_CONVERGED = 0,
  F111SIM_TRIM_OUT_OF_RANGE = 1,
  F111SIM_TRIM_INSUFFICIENT_THRUST = 2,
  F111SIM_TRIM_LIFT_LIMIT = 3,
  F111SIM_TRIM_ELEVATOR_LIMIT = 4,
  F111SIM_TRIM_NO_CONVERGENCE = 5,
  F111SIM_TRIM_STICK_AT_STOP = 6,
  F111SIM_TRIM_PEDAL_AT_STOP = 7
} f111sim_trim_status;

typedef struct f111sim_database f111sim_database;
typedef struct f111sim_trim_result f111sim_trim_result;
typedef struct f111sim_flight f111sim_flight;
typedef struct f111sim_snapshot f111sim_snapshot;

/* The pilot's controls, the report's u1..u4: throttle lever 1..15,
 * stick_lon -1 (full aft) .. 0.64 (full forward), stick_lat and pedal
 * -1..1 (positive left). Fixed layout. */
typedef struct f111sim_controls {
  double stick_lon;
  double stick_lat;
  double pedal;
  double throttle;
} f111sim_controls;

/* A trim condition, as `f111sim trim` takes it. Optional fields are NaN
 * when not given; exactly one of mach and tas_mps is given. */
typedef struct f111sim_trim_condition {
  size_t struct_size; /* sizeof(f111sim_trim_condition), set by _init */
  double mass_kg;     /* 22600 .. 40800 */
  double sweep_deg;   /* 16 .. 72.5 */
  double altitude_ft; /* 10 .. 50000 */
  double mach;        /* NaN unless the speed is a Mach number */
  double tas_mps;     /* NaN unless the speed is a true airspeed */
  double drag_index;  /* weapons drag index, >= 0 */
  double heading_deg;
  double turn_g;          /* NaN, or a level turn at this load factor */
  double turn_rate_degps; /* NaN, or a turn at this rate */
  double bank_deg;        /* NaN, or a turn at this bank */
  double pullup_g;        /* NaN, or a pull-up at this load factor */
  double gamma_deg;       /* climb angle, 0 for level */
  double sideslip_deg;    /* NaN, or a steady sideslip */
} f111sim_trim_condition;

/* The flight loop's options (f111::FlightOptions). */
typedef struct f111sim_flight_options {
  size_t struct_size;        /* sizeof(f111sim_flight_options), set by _init */
  double simulation_rate_hz; /* 60 .. 1000 */
  double output_rate_hz;     /* simulation_rate_hz / output_rate_hz whole */
  int hold_wings_and_speed;  /* 1 (the default): the axes a commanded manoeuvre does not fly
                                are held wings level and at its start speed; 0: they keep
                                their controls (the report; needed to serialize snapshots) */
  double transfer_time_constant_s;
} f111sim_flight_options;

/* Versions: the library's at run time, which may be newer than the
 * header's (a program checks f111sim_abi_version() == F111SIM_C_ABI_VERSION). */
F111SIM_API const char* f111sim_version(void);
F111SIM_API int f111sim_version_number(void);
F111SIM_API int f111sim_abi_version(void);

/* The last error on this thread, "" after a call that succeeded. */
F111SIM_API const char* f111sim_last_error(void);
/* Names: "ok", "invalid_argument", ...; the library's own for flight and
 * trim statuses ("flying", "ground_contact", ...; "converged", "lift
 * limit", ...); "unknown" for a value not listed. */
F111SIM_API const char* f111sim_result_name(int result);
F111SIM_API const char* f111sim_flight_status_name(int status);
F111SIM_API const char* f111sim_trim_status_name(int status);

/* The aircraft database: variant ("windtunnel", "flighttest") from
 * data_dir/database/. data_dir NULL or "" means the library's look-up
 * (F111_DATA_DIR, then the installed share/f111sim; docs/embedding.md),
 * and the copy built into the library when no data folder is found. */
F111SIM_API int f111sim_database_load(const char* data_dir, const char* variant,
                                      f111sim_database** out);
F111SIM_API void f111sim_database_free(f111sim_database* database);

/* Defaults: 30 000 kg, 26 deg, 400 ft, M 0.7, level wings-level flight. */
F111SIM_API void f111sim_trim_condition_init(f111sim_trim_condition* condition);
/* Trims (report §2.4). On F111SIM_OK and on F111SIM_ERROR_TRIM_FAILED *out
 * is a trim result (free it); the latter's status and message say why. */
F111SIM_API int f111sim_trim(const f111sim_database* database,
                             const f111sim_trim_condition* condition, f111sim_trim_result** out);
F111SIM_API void f111sim_trim_free(f111sim_trim_result* trim);
F111SIM_API int f111sim_trim_get_status(const f111sim_trim_result* trim, int* status);
/* Why the trim ended as it did ("" when converged). */
F111SIM_API const char* f111sim_trim_message(const f111sim_trim_result* trim);
/* The report's Appendix E trim block. */
F111SIM_API const char* f111sim_trim_report(const f111sim_trim_result* trim);
F111SIM_API int f111sim_trim_controls(const f111sim_trim_result* trim, f111sim_controls* controls);
/* An all.csv column at the trimmed state (see f111sim_column_name). */
F111SIM_API int f111sim_trim_column(const f111sim_trim_result* trim, const char* name,
                                    double* value);

/* Defaults: 60 Hz, 10 Hz outputs, held controls, 1 s transfer. */
F111SIM_API void f111sim_flight_options_init(f111sim_flight_options* options);
/* A flight at rest at a converged trim; options NULL for the defaults. */
F111SIM_API int f111sim_flight_from_trim(const f111sim_trim_result* trim,
                                         const f111sim_flight_options* options,
                                         f111sim_flight** out);
/* A scenario file's flight (docs/scenarios.md): trimmed at its condition,
 * its manoeuvres flown in turn with the report's sequencing by
 * f111sim_flight_step; data_dir NULL or "" for the scenario's own. A trim
 * that fails is F111SIM_ERROR_TRIM_FAILED (no flight). */
F111SIM_API int f111sim_flight_from_scenario(const char* scenario_file, const char* data_dir,
                                             f111sim_flight** out);
F111SIM_API void f111sim_flight_free(f111sim_flight* flight);

/* `count` steps (>= 1) with the active manoeuvre, or with none the
 * controls in force; stops early when the flight ends. *status (may be
 * NULL) receives the flight status. A flight that ended is not an error:
 * the call returns F111SIM_OK and the status says how it stands. */
F111SIM_API int f111sim_flight_step(f111sim_flight* flight, int64_t count, int* status);
/* `count` steps under the pilot's controls (clamped to their travel); ends
 * the active manoeuvre and any scenario sequence. */
F111SIM_API int f111sim_flight_step_pilot(f111sim_flight* flight, const f111sim_controls* controls,
                                          int64_t count, int* status);
/* Starts a manoeuvre now, given as a scenario's manoeuvre entry in JSON,
 * e.g. {"type": "level_turn", "duration_s": 20, "load_factor": 2};
 * bumpless nonzero keeps the controls continuous. Ends a scenario sequence. */
F111SIM_API int f111sim_flight_command_json(f111sim_flight* flight, const char* manoeuvre_json,
                                            int bumpless, int* status);
/* Steps until the time reaches t_s (to within half a step) or the flight
 * ends. */
F111SIM_API int f111sim_flight_advance_to(f111sim_flight* flight, double t_s, int* status);

F111SIM_API int f111sim_flight_get_status(const f111sim_flight* flight, int* status);
/* Why the flight ended ("" while it flies or after it completed). */
F111SIM_API const char* f111sim_flight_failure(const f111sim_flight* flight);
F111SIM_API int f111sim_flight_time(const f111sim_flight* flight, double* time_s);
F111SIM_API int f111sim_flight_dt(const f111sim_flight* flight, double* dt_s);
F111SIM_API int f111sim_flight_step_count(const f111sim_flight* flight, int64_t* steps);
/* *done = 1 with no manoeuvre active (or it has flown its duration) and no
 * scenario manoeuvre left. */
F111SIM_API int f111sim_flight_done(const f111sim_flight* flight, int* done);
F111SIM_API int f111sim_flight_controls(const f111sim_flight* flight, f111sim_controls* controls);

/* The 53 states in the report's order (alpha_rad, ..., mass_kg, x15, ...).
 * f111sim_state_name returns NULL past the end. */
F111SIM_API size_t f111sim_state_count(void);
F111SIM_API const char* f111sim_state_name(size_t index);
/* values has room for `count` >= f111sim_state_count() doubles. */
F111SIM_API int f111sim_flight_state(const f111sim_flight* flight, double* values, size_t count);

/* The all.csv columns (docs/tracks.md, issue 7), in file order.
 * f111sim_column_name returns NULL past the end. */
F111SIM_API size_t f111sim_column_count(void);
F111SIM_API const char* f111sim_column_name(size_t index);
F111SIM_API int f111sim_column_index(const char* name, size_t* index);
F111SIM_API int f111sim_flight_column(const f111sim_flight* flight, size_t index, double* value);
F111SIM_API int f111sim_flight_column_by_name(const f111sim_flight* flight, const char* name,
                                              double* value);
/* Every column at once, values with room for `count` >= f111sim_column_count(). */
F111SIM_API int f111sim_flight_columns(const f111sim_flight* flight, double* values, size_t count);

/* Snapshots of the whole flight (time, aircraft, controls, the active
 * manoeuvre with every controller state, the scenario's position):
 * restoring one and stepping reproduces the flight bit for bit. A snapshot
 * belongs to the flight's model and rate: it can be set on the flight it
 * was taken from or another flight started from the same trim result (at
 * the same rate); anything else is F111SIM_ERROR_INPUT. */
F111SIM_API int f111sim_flight_get_snapshot(const f111sim_flight* flight, f111sim_snapshot** out);
F111SIM_API int f111sim_flight_set_snapshot(f111sim_flight* flight,
                                            const f111sim_snapshot* snapshot);
F111SIM_API void f111sim_snapshot_free(f111sim_snapshot* snapshot);
F111SIM_API int f111sim_snapshot_time(const f111sim_snapshot* snapshot, double* time_s);
/* To bytes: with buffer NULL (or too small) *size receives the size needed
 * (F111SIM_OK, or F111SIM_ERROR_BUFFER_TOO_SMALL). Only a snapshot of a
 * flying aircraft under the pilot's controls or at rest (no manoeuvre
 * active) can be written: F111SIM_ERROR_UNSUPPORTED otherwise. The bytes
 * hold the 53 states, the controls and the time (docs/c_api.md). */
F111SIM_API int f111sim_snapshot_serialize(const f111sim_snapshot* snapshot, void* buffer,
                                           size_t capacity, size_t* size);
/* From bytes written by f111sim_snapshot_serialize, for `flight`'s model:
 * restoring it gives the same states bit for bit (time to rounding). */
F111SIM_API int f111sim_snapshot_deserialize(const f111sim_flight* flight, const void* buffer,
                                             size_t size, f111sim_snapshot** out);

#ifdef __cplusplus
}
#endif

#endif /* F111SIM_H */
