/* startup_bench: what a whole command costs, as a ratio to an empty C program started in the same
 * run (docs/BENCHMARKS.md, "Start-up and whole commands"). Each case is a fresh process, the cases
 * are interleaved round by round, and each row prints the median wall and CPU time of its rounds:
 *   meo --version; meo info, convert and a spline edit ("raise your right hand") of a 2.6 s clip
 *   (cmu-cc/007_01) and of a 10-minute clip (that clip tiled, written to a temporary folder);
 *   `import meo` and one edit in Python; dlopen(libmeo.so) and one edit through the C ABI.
 * usage: startup_bench [--rounds N] [--long-rounds N]   (defaults 15 and 5)
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "proc_timing.h"

#define MAX_ROUNDS 64

typedef int (*status_fn)();

/* Child mode: dlopen libmeo, load the clip, one plain-language spline edit; prints its ms. */
static int child_capi(const char* lib, const char* clip) {
  const double t0 = proc_now_ms();
  void* h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    fprintf(stderr, "startup_bench: %s\n", dlerror());
    return 1;
  }
  int (*motion_load)(void**, const char*, const void*) =
      (int (*)(void**, const char*, const void*))dlsym(h, "meo_motion_load");
  int (*session_create)(void**, const void*, const void*) =
      (int (*)(void**, const void*, const void*))dlsym(h, "meo_session_create");
  int (*edit_text)(int*, void*, const char*, const char*, const void*) =
      (int (*)(int*, void*, const char*, const char*, const void*))dlsym(h, "meo_session_edit_text");
  const char* (*last_error)(void) = (const char* (*)(void))dlsym(h, "meo_last_error_message");
  void *motion = NULL, *session = NULL;
  int index = -1;
  /* NULL session options: the defaults, the spline infill (include/meo/meo_session.h). */
  if (motion_load(&motion, clip, NULL) != 0 || session_create(&session, motion, NULL) != 0 ||
      edit_text(&index, session, "raise your right hand", NULL, NULL) != 0 || index != 1) {
    fprintf(stderr, "startup_bench: C ABI edit failed: %s\n", last_error());
    return 1;
  }
  printf("%.3f\n", proc_now_ms() - t0);
  return 0;
}

/* Writes `src` tiled to at least `seconds` (the MOTION lines repeated) to `dst`. */
static int write_tiled(const char* src, const char* dst, double seconds) {
  FILE* in = fopen(src, "r");
  if (!in) return -1;
  static char line[1 << 16];
  char** frames = NULL;
  size_t n = 0, cap = 0;
  double frame_time = 0;
  FILE* out = fopen(dst, "w");
  int in_motion = 0;
  while (out && fgets(line, sizeof line, in)) {
    if (!in_motion) {
      if (strncmp(line, "Frames:", 7) == 0) continue;
      if (strncmp(line, "Frame Time:", 11) == 0) {
        frame_time = atof(line + 11);
        in_motion = 1;
        continue;
      }
      fputs(line, out);
      continue;
    }
    if (n == cap) frames = realloc(frames, (cap = cap ? 2 * cap : 256) * sizeof *frames);
    frames[n++] = strdup(line);
  }
  fclose(in);
  if (!out || n == 0 || frame_time <= 0) return -1;
  const size_t total = (size_t)(seconds / frame_time) + 1;
  fprintf(out, "Frames: %zu\nFrame Time: %.7f\n", total, frame_time);
  for (size_t i = 0; i < total; ++i) fputs(frames[i % n], out);
  for (size_t i = 0; i < n; ++i) free(frames[i]);
  free(frames);
  return fclose(out);
}

typedef struct {
  const char* label;
  char* argv[12];
  int long_clip;
  double wall[MAX_ROUNDS], cpu[MAX_ROUNDS];
  int runs, failed;
} Case;

static void run_case(Case* c) {
  double wall = 0, cpu = 0;
  if (proc_run(c->argv, &wall, NULL, &cpu, 1) < 0) ++c->failed;
  c->wall[c->runs] = wall;
  c->cpu[c->runs] = cpu;
  ++c->runs;
}

static double med_wall(Case* c) { return proc_median(c->wall, c->runs); }
static double med_cpu(Case* c) { return proc_median(c->cpu, c->runs); }

int main(int argc, char** argv) {
  if (argc >= 4 && strcmp(argv[1], "--capi") == 0) return child_capi(argv[2], argv[3]);
  int rounds = 15, long_rounds = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (strcmp(argv[i], "--rounds") == 0) rounds = atoi(argv[i + 1]);
    if (strcmp(argv[i], "--long-rounds") == 0) long_rounds = atoi(argv[i + 1]);
  }
  if (rounds < 1 || rounds > MAX_ROUNDS || long_rounds < 1 || long_rounds > rounds) {
    fprintf(stderr, "usage: startup_bench [--rounds 1..%d] [--long-rounds 1..rounds]\n", MAX_ROUNDS);
    return 2;
  }
  char dir[] = "/tmp/meo-startup-XXXXXX";
  if (!mkdtemp(dir)) return 1;
  char clip[] = MEO_MOCAP_DIR "/cmu-cc/007_01.bvh", longclip[256], out[256], pyedit[1024];
  snprintf(longclip, sizeof longclip, "%s/ten_minutes.bvh", dir);
  snprintf(out, sizeof out, "%s/out.bvh", dir);
  if (write_tiled(clip, longclip, 600.0) != 0) {
    fprintf(stderr, "startup_bench: cannot write %s\n", longclip);
    return 1;
  }
  setenv("PYTHONPATH", MEO_BENCH_PYTHONPATH, 1);
  setenv("MEO_LIBRARY", MEO_BENCH_LIB, 1);
  snprintf(pyedit, sizeof pyedit,
           "import meo\nwith meo.load('%s') as clip:\n    meo.Session(clip).edit('raise your right hand')\n", clip);
  char* cli = MEO_BENCH_CLI;
  char* e = "raise your right hand";
  Case cases[] = {
      {"empty C program", {MEO_BENCH_EMPTY, NULL}, 0},
      {"meo --version", {cli, "--version", NULL}, 0},
      {"meo info (2.6 s clip)", {cli, "info", clip, NULL}, 0},
      {"meo convert (2.6 s clip)", {cli, "convert", clip, out, NULL}, 0},
      {"meo edit, spline (2.6 s clip)", {cli, "edit", clip, e, "-o", out, "--infiller", "spline", "--quiet", NULL}, 0},
      {"python3 -c pass", {"/usr/bin/python3", "-c", "pass", NULL}, 0},
      {"python: import meo + one edit", {"/usr/bin/python3", "-c", pyedit, NULL}, 0},
      {"C ABI: dlopen + one edit", {argv[0], "--capi", MEO_BENCH_LIB, clip, NULL}, 0},
      {"meo info (10 min clip)", {cli, "info", longclip, NULL}, 1},
      {"meo convert (10 min clip)", {cli, "convert", longclip, out, NULL}, 1},
      {"meo edit, spline (10 min clip)",
       {cli, "edit", longclip, e, "-o", out, "--infiller", "spline", "--quiet", NULL},
       1},
  };
  const int n = (int)(sizeof cases / sizeof *cases);
  proc_print_load();
  for (int r = 0; r < rounds; ++r)
    for (int i = 0; i < n; ++i)
      if (!cases[i].long_clip || r < long_rounds) run_case(&cases[i]);
  const double empty = med_wall(&cases[0]);
  printf("%-34s %6s %10s %10s %8s\n", "command", "runs", "wall ms", "cpu ms", "x empty");
  int failed = 0;
  for (int i = 0; i < n; ++i) {
    Case* c = &cases[i];
    const double w = med_wall(c);
    printf("%-34s %6d %10.2f %10.2f %8.1f%s\n", c->label, c->runs, w, med_cpu(c), w / empty,
           c->failed ? "  (FAILED)" : "");
    failed |= c->failed != 0;
  }
  const double version = med_wall(&cases[1]) / empty, edit = med_wall(&cases[4]) / empty;
  const double lconv = med_wall(&cases[9]), ledit = med_wall(&cases[10]);
  printf("meo --version: %.1fx an empty program (target <= 2)\n", version);
  printf("meo edit of the 2.6 s clip: %.1fx an empty program (target <= 6)\n", edit);
  printf("10-minute clip: the edit takes %.2fx the convert (reading and writing the same file)\n", ledit / lconv);
  unlink(longclip);
  unlink(out);
  rmdir(dir);
  return failed;
}
