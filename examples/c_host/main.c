/* A host in C: replays a trajectory (a CSV whose header names t, phi, theta, psi, ax,
 * ay, az, p, q, r, in any order among other columns; '#' lines skipped) through the C
 * interface and writes the
 * command at the pilot's head, t,x_c,y_c,z_c,phi_c,theta_c,psi_c, one row per frame —
 * the same numbers as `washout replay INPUT --preset PRESET --machine MACHINE
 * --heading washout` writes in those columns (ALGORITHM classical: `washout replay INPUT
 * --algorithm classical [--preset PRESET] --machine MACHINE --heading washout`).
 *
 * PRESET may be a preset file (a path ending in .json, as `washout presets --recommended
 * MACHINE` names): the same numbers as `washout replay INPUT --preset-file FILE --machine
 * MACHINE`.
 *
 * Usage: washout_c_host INPUT.csv PRESET|FILE.json|- MACHINE OUTPUT.csv [quasi-optimum|classical]
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <washout/washout.h>

/* The columns a replay needs, found by name in the header (other columns are skipped). */
static const char* const kNames[10] = {"t", "phi", "theta", "psi", "ax", "ay", "az", "p", "q", "r"};
static int column[10];

static int read_header(FILE* in) {
  char line[8192];
  while (fgets(line, sizeof line, in) != NULL) {
    if (line[0] == '#') continue; /* the units line */
    for (int i = 0; i < 10; ++i) column[i] = -1;
    int c = 0;
    for (char* tok = strtok(line, ",\r\n"); tok != NULL; tok = strtok(NULL, ",\r\n"), ++c) {
      for (int i = 0; i < 10; ++i) {
        if (strcmp(tok, kNames[i]) == 0) column[i] = c;
      }
    }
    for (int i = 0; i < 10; ++i) {
      if (column[i] < 0) return -1;
    }
    return 1;
  }
  return 0;
}

static int read_row(FILE* in, double row[10]) {
  char line[8192];
  while (fgets(line, sizeof line, in) != NULL) {
    if (line[0] == '#') continue;
    char* p = line;
    int found = 0;
    for (int c = 0; *p != '\0' && *p != '\n'; ++c) {
      char* end = NULL;
      const double v = strtod(p, &end);
      if (end == p) return -1;
      for (int i = 0; i < 10; ++i) {
        if (column[i] == c) {
          row[i] = v;
          ++found;
        }
      }
      p = (*end == ',') ? end + 1 : end;
    }
    return found == 10 ? 1 : -1;
  }
  return 0;
}

static washout_input input_of(const double row[10], double dt) {
  washout_input in;
  memset(&in, 0, sizeof in);
  in.struct_size = sizeof in;
  in.dt = dt;
  for (int i = 0; i < 3; ++i) {
    in.attitude[i] = row[1 + i];
    in.accel[i] = row[4 + i];
    in.omega[i] = row[7 + i];
  }
  in.accel_kind = WASHOUT_ACCEL_INERTIAL;
  return in;
}

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    fprintf(stderr,
            "usage: %s INPUT.csv PRESET|FILE.json|- MACHINE OUTPUT.csv [quasi-optimum|classical]\n",
            argv[0]);
    return 2;
  }
  FILE* in = fopen(argv[1], "r");
  if (in == NULL) {
    fprintf(stderr, "cannot open %s\n", argv[1]);
    return 2;
  }
  static double rows[2][10];
  if (read_header(in) != 1) {
    fprintf(stderr, "%s: no header naming t, phi, theta, psi, ax, ay, az, p, q, r\n", argv[1]);
    return 2;
  }
  if (read_row(in, rows[0]) != 1 || read_row(in, rows[1]) != 1) {
    fprintf(stderr, "%s: fewer than two rows\n", argv[1]);
    return 2;
  }
  washout_config config;
  memset(&config, 0, sizeof config); /* heading 0: the yaw washout */
  config.struct_size = sizeof config;
  const size_t len = strlen(argv[2]);
  if (len > 5 && strcmp(argv[2] + len - 5, ".json") == 0) {
    config.preset_file = argv[2]; /* its algorithm, preset and values */
  } else {
    config.preset = strcmp(argv[2], "-") == 0 ? NULL : argv[2]; /* "-": the classical's defaults */
  }
  config.algorithm = argc == 6 ? argv[5] : NULL; /* NULL: the quasi-optimum */
  config.machine = argv[3];
  config.dt = rows[1][0] - rows[0][0];
  washout_filter* f = NULL;
  int st = washout_create(&config, &f);
  if (st != WASHOUT_OK) {
    fprintf(stderr, "washout_create: %s: %s\n", washout_status_string(st), washout_last_error());
    return 1;
  }
  FILE* out = fopen(argv[4], "w");
  if (out == NULL) {
    fprintf(stderr, "cannot write %s\n", argv[4]);
    washout_destroy(f);
    return 2;
  }
  fprintf(out, "t,x_c,y_c,z_c,phi_c,theta_c,psi_c\n");
  washout_input first = input_of(rows[0], 0.0);
  st = washout_engage(f, &first);
  double row[10], t_prev = rows[0][0];
  memcpy(row, rows[0], sizeof row);
  int have = 1, n = 0;
  while (st == WASHOUT_OK && have == 1) {
    washout_input frame = input_of(row, n == 0 ? 0.0 : row[0] - t_prev);
    washout_output cmd;
    memset(&cmd, 0, sizeof cmd);
    cmd.struct_size = sizeof cmd;
    st = washout_step(f, &frame, &cmd);
    if (st != WASHOUT_OK) break;
    fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", row[0], cmd.position[0],
            cmd.position[1], cmd.position[2], cmd.gimbal_angles[0], cmd.gimbal_angles[1],
            cmd.gimbal_angles[2]);
    t_prev = row[0];
    ++n;
    if (n == 1) {
      memcpy(row, rows[1], sizeof row);
    } else {
      have = read_row(in, row);
    }
  }
  fclose(in);
  fclose(out);
  washout_destroy(f);
  if (st != WASHOUT_OK || have < 0) {
    fprintf(stderr, "frame %d: %s\n", n, have < 0 ? "unreadable row" : washout_status_string(st));
    return 1;
  }
  printf("%d frames through %s on %s\n", n, argv[2], argv[3]);
  return 0;
}
