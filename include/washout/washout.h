/* washout.h: the C interface for hosts (C99; no C++ in it).
 *
 * One filter is the one pipeline every front end runs (washout/pipeline.hpp): the
 * washout law of a preset, the machine it drives, and the machine's limit stage, with
 * the states parked, engaging, running, frozen and parking.  A host that calls
 * washout_engage on its first frame and then washout_step on every frame, the first
 * included, gets exactly what `washout replay --preset P --machine M --heading washout`
 * writes in its columns x_c ... psi_c (with washout_config.algorithm "classical",
 * `washout replay --algorithm classical [--preset P] --machine M --heading washout`).
 *
 * Units and axes (docs/conventions.md): ft, rad, s.  Inertial axes x north (forward at
 * the start), y east (right), z down; body axes x forward, y right, z down; Euler angles
 * are the conventional yaw-pitch-roll (phi, theta, psi).  Status 0 is success; no call
 * throws; a filter is for one thread at a time.  Every struct begins with struct_size,
 * which the caller sets to sizeof(the struct), so that later versions can grow them.
 */
#ifndef WASHOUT_WASHOUT_H
#define WASHOUT_WASHOUT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. */
enum {
  WASHOUT_OK = 0,
  WASHOUT_NOT_INITIALIZED = 1,    /* step before engage */
  WASHOUT_NON_FINITE_SAMPLE = 2,  /* the frame holds a NaN or an Inf: refused, nothing changed */
  WASHOUT_DIVISION_BY_ZERO = 3,   /* listing arithmetic only */
  WASHOUT_NON_FINITE_RESULT = 4,  /* the result would not be finite: refused */
  WASHOUT_NOT_ENGAGED = 5,        /* step while parked */
  WASHOUT_WRONG_STATE = 6,        /* that transition is not allowed from this state */
  WASHOUT_STEP_LENGTH = 7,        /* a step length the law does not take */
  WASHOUT_INVALID_ARGUMENT = 100, /* a NULL pointer, a struct_size too small, a bad field */
  WASHOUT_UNKNOWN_PRESET = 101,
  WASHOUT_UNKNOWN_MACHINE = 102, /* neither a built-in name nor a readable machine file */
  WASHOUT_FRAME_TIME = 103,      /* this frame's dt differs from the configured dt */
  WASHOUT_INTERNAL_ERROR = 199
};

/* Heading reference (washout_config.heading). */
enum {
  WASHOUT_HEADING_DEFAULT = 0, /* the safe default: WASHOUT_HEADING_WASHOUT */
  WASHOUT_HEADING_NONE = 1,    /* the host's axes */
  WASHOUT_HEADING_INITIAL = 2, /* the first frame's heading is north */
  WASHOUT_HEADING_WASHOUT = 3  /* the reference follows the aircraft's heading: yaw washes out */
};

/* What washout_input.accel holds. */
enum {
  WASHOUT_ACCEL_INERTIAL = 0, /* r'' of the pilot station, inertial axes, z down (1 g level: 0) */
  WASHOUT_ACCEL_SPECIFIC_FORCE = 1 /* specific force at the pilot, body axes (level: 0, 0, -g) */
};

/* Machine states (washout_output.state). */
enum {
  WASHOUT_STATE_PARKED = 0,
  WASHOUT_STATE_ENGAGING = 1,
  WASHOUT_STATE_RUNNING = 2,
  WASHOUT_STATE_FROZEN = 3,
  WASHOUT_STATE_PARKING = 4,
  WASHOUT_STATE_STOPPED = 5 /* emergency stop (the platform stage's; not a filter's state) */
};

typedef struct washout_filter washout_filter;

typedef struct washout_config {
  size_t struct_size;  /* sizeof(washout_config) */
  const char* preset;  /* a preset name (washout presets), e.g. "landing-case2-stable": required
                          for the quasi-optimum; for the classical, its index weights, heading
                          and law limits, or NULL for the defaults */
  const char* machine; /* a built-in machine name (washout machines) or a machine file: required */
  double dt;           /* the nominal frame time, s: 1e-4 to 0.1 (10 kHz to 10 Hz); within 1 ppm
                          of a whole rate's period (1/120 computed or printed in floating point),
                          the law runs at that period, as every front end does */
  int heading;         /* WASHOUT_HEADING_*; 0 takes the default, the yaw washout */
  const char*
      algorithm;           /* "quasi-optimum" or "classical"; NULL: the quasi-optimum.  A later
                              field: a caller whose struct_size ends before it gets the quasi-optimum */
  const char* preset_file; /* a preset file's path (what `washout tune` writes; `washout presets
                              --recommended MACHINE` names the recommended one), or NULL: its
                              algorithm (algorithm, if set, must agree), its preset unless preset
                              is set (with it preset may be NULL) and its values, as
                              `washout replay --preset-file` takes it; with heading DEFAULT the
                              file's (or its preset's) heading stage.  A later field. */
} washout_config;

typedef struct washout_input {
  size_t struct_size; /* sizeof(washout_input) */
  double dt;          /* this frame's time step, s; 0 means the configured dt */
  double attitude[3]; /* phi, theta, psi, rad */
  double accel[3];    /* ft/s^2, as accel_kind says */
  int accel_kind;     /* WASHOUT_ACCEL_* */
  double gravity;     /* the host's g, ft/s^2, 16.087 to 64.348 (0.5 to 2 g; 0: 32.174) */
  double omega[3];    /* body rates p, q, r, rad/s */
} washout_input;

typedef struct washout_output {
  size_t struct_size;      /* sizeof(washout_output) */
  double position[3];      /* the command at the pilot's head, ft: x_c, y_c, z_c */
  double gimbal_angles[3]; /* phi_c, theta_c, psi_c of the pitch-yaw-roll gimbals, rad */
  double velocity[3];      /* the command's velocity at the head, ft/s */
  double gimbal_rates[3];  /* rad/s */
  double legs[6];   /* a hexapod's leg lengths, ft (a gantry's axes x, y, z, phi, theta, psi) */
  unsigned limited; /* the limits that acted on this step (0: the law's command passed) */
  int state;        /* WASHOUT_STATE_* */
} washout_output;

/* Creates a filter (parked).  On failure *out is NULL and washout_last_error() says why. */
int washout_create(const washout_config* config, washout_filter** out);
/* Initialises the law from the first frame and starts the fade from neutral. */
int washout_engage(washout_filter* f, const washout_input* first);
/* One frame: the host's motion in, the machine's command out. */
int washout_step(washout_filter* f, const washout_input* in, washout_output* out);
/* The host fell silent this frame: the pipeline goes on (holding, fading, parking). */
int washout_idle(washout_filter* f, washout_output* out);
/* Brake to rest and hold (the host paused); washout_resume continues. */
int washout_freeze(washout_filter* f);
int washout_resume(washout_filter* f);
/* Fade to neutral within the limits, then parked. */
int washout_park(washout_filter* f);
/* A constant English description of a status code. */
const char* washout_status_string(int status);
/* The message of the last failed washout_create on this thread ("" if none). */
const char* washout_last_error(void);
/* Frees f; NULL is a no-op.  f is invalid afterwards: a second washout_destroy of the same
   pointer, or any call with it, is undefined behaviour (as free() twice is); set your
   pointer to NULL after it. */
void washout_destroy(washout_filter* f);

#ifdef __cplusplus
}
#endif

#endif /* WASHOUT_WASHOUT_H */
