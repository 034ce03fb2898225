/* load_bench: what it costs to load meo (issue 16, docs/BENCHMARKS.md "Loading libmeo").
 * One run measures, each in fresh processes (this program re-executes itself for each sample):
 *   - the number of libraries `ldd libmeo.so` lists, and whether any is torch, curl, cairo, gdal or icu;
 *   - dlopen(libmeo.so) + meo_version(), median of 25 processes (time inside the process);
 *   - a whole-process `meo edit CLIP "kick higher" --infiller spline`, median of 10 (wall time), and
 *     its peak RSS;
 *   - the first learned edit in a process (dlopen libmeo, load the clip, a session with infiller
 *     "diffusion", which loads libmeo_diffusion.so and the model, one edit), median of 5, against a
 *     bare dlopen(libtorch) in fresh processes of the same run, median of 5.
 * usage: load_bench [LIBMEO CLI CLIP TORCHLIB]  (defaults: this build's, cmu-cc/007_01.bvh)
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "proc_timing.h"

/* ---- child modes: print one number (ms) on stdout ---- */

static int child_dlopen(const char* lib) {
  const double t0 = proc_now_ms();
  void* h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    fprintf(stderr, "load_bench: %s\n", dlerror());
    return 1;
  }
  const char* (*version)(void) = (const char* (*)(void))dlsym(h, "meo_version");
  if (!version || !version()[0]) return 1;
  printf("%.3f\n", proc_now_ms() - t0);
  return 0;
}

typedef int (*status_fn)();
static int child_learned(const char* lib, const char* clip) {
  const double t0 = proc_now_ms();
  void* h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    fprintf(stderr, "load_bench: %s\n", dlerror());
    return 1;
  }
  int (*motion_load)(void**, const char*, const void*) =
      (int (*)(void**, const char*, const void*))dlsym(h, "meo_motion_load");
  int (*options_init)(void*, unsigned) = (int (*)(void*, unsigned))dlsym(h, "meo_session_options_init");
  int (*session_create)(void**, const void*, const void*) =
      (int (*)(void**, const void*, const void*))dlsym(h, "meo_session_create");
  int (*session_run)(int*, void*, const char*, const char*) =
      (int (*)(int*, void*, const char*, const char*))dlsym(h, "meo_session_run");
  int (*report_json)(char**, const void*, int) = (int (*)(char**, const void*, int))dlsym(h, "meo_session_report_json");
  const char* (*last_error)(void) = (const char* (*)(void))dlsym(h, "meo_last_error_message");
  /* meo_session_options, version 3 (include/meo/meo_session.h). */
  struct {
    unsigned int version;
    const char *rig, *rig_map_path;
    double window_seconds;
    int foot_cleanup, preserve_extrema;
    const char *infiller, *model_dir;
    int diffusion_steps;
    const void *model, *translator;
  } o;
  void *motion = NULL, *session = NULL;
  int index = -1;
  char* report = NULL;
  if (motion_load(&motion, clip, NULL) != 0 || options_init(&o, 3) != 0) goto fail;
  o.infiller = "diffusion";
  if (session_create(&session, motion, &o) != 0) goto fail;
  if (session_run(&index, session,
                  "def edit():\n    load_motion(\"motion_0\")\n"
                  "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))\n"
                  "    save_motion(\"motion_1\")\n",
                  NULL) != 0)
    goto fail;
  if (report_json(&report, session, index) != 0 || !strstr(report, "\"infiller\": \"diffusion\"")) goto fail;
  printf("%.3f\n", proc_now_ms() - t0);
  return 0;
fail:
  fprintf(stderr, "load_bench: learned edit failed: %s\n", last_error());
  return 1;
}

/* ---- parent ---- */

static const char* self_path;
static double last_cpu_ms; /* user + system time of the last run()'s process */

int main(int argc, char** argv) {
  self_path = argv[0];
  if (argc >= 3 && strcmp(argv[1], "--dlopen") == 0) return child_dlopen(argv[2]);
  if (argc >= 4 && strcmp(argv[1], "--learned") == 0) return child_learned(argv[2], argv[3]);
  if (argc >= 3 && strcmp(argv[1], "--torch") == 0) {
    const double t0 = proc_now_ms();
    /* The flags libmeo's module loader uses for libmeo_diffusion.so (and so for libtorch under it). */
    if (!dlopen(argv[2], RTLD_LAZY | RTLD_LOCAL)) {
      fprintf(stderr, "load_bench: %s\n", dlerror());
      return 1;
    }
    printf("%.3f\n", proc_now_ms() - t0);
    return 0;
  }
  const char* lib = argc > 1 ? argv[1] : MEO_BENCH_LIB;
  const char* cli = argc > 2 ? argv[2] : MEO_BENCH_CLI;
  const char* clip = argc > 3 ? argv[3] : MEO_MOCAP_DIR "/cmu-cc/007_01.bvh";
  proc_print_load();
  const char* torch = argc > 4 ? argv[4] : MEO_BENCH_TORCH;
  int failed = 0;

  /* ldd */
  char cmd[4200];
  snprintf(cmd, sizeof cmd, "ldd '%s'", lib);
  FILE* p = popen(cmd, "r");
  int count = 0, heavy = 0;
  char line[1024];
  while (p && fgets(line, sizeof line, p)) {
    if (!strstr(line, "=>") && !strstr(line, "ld-linux")) continue;
    ++count;
    const char* bad[] = {"torch", "curl", "cairo", "gdal", "icu"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; ++i) {
      if (strstr(line, bad[i])) {
        ++heavy;
        printf("  heavy library: %s", line);
      }
    }
  }
  if (p) pclose(p);
  printf("libmeo.so: %s\n", lib);
  printf("ldd libmeo.so: %d libraries, %d of torch/curl/cairo/gdal/icu (target <= 15, none)\n", count, heavy);
  failed |= count > 15 || heavy > 0;

  /* dlopen + meo_version */
  double v[25];
  for (int i = 0; i < 25; ++i) {
    char* a[] = {(char*)self_path, "--dlopen", (char*)lib, NULL};
    v[i] = proc_run(a, NULL, NULL, &last_cpu_ms, 0);
    if (v[i] < 0) failed = 1;
  }
  const double dl = proc_median(v, 25);
  printf("dlopen + meo_version(): median %.2f ms over 25 processes (min %.2f, max %.2f; target <= 20 ms)\n", dl, v[0],
         v[24]);
  failed |= dl > 20;

  /* meo edit --infiller spline, whole process */
  double w[10], wc[10];
  long rss = 0;
  for (int i = 0; i < 10; ++i) {
    char out[64];
    snprintf(out, sizeof out, "/tmp/load_bench_%d.bvh", (int)getpid());
    char* a[] = {(char*)cli, "edit", (char*)clip, "kick higher", "-o", out, "--infiller", "spline", "--quiet", NULL};
    long r = 0;
    if (proc_run(a, &w[i], &r, &last_cpu_ms, 0) < 0) failed = 1;
    wc[i] = last_cpu_ms;
    if (r > rss) rss = r;
    unlink(out);
  }
  const double edit = proc_median(w, 10);
  printf("meo edit --infiller spline (%s): median %.1f ms whole process over 10 (target <= 100 ms)\n", clip, edit);
  printf("  its CPU time (user + system): median %.1f ms\n", proc_median(wc, 10));
  printf("peak RSS of that spline-only edit: %.1f MB\n", rss / 1024.0);
  failed |= edit > 100;

  /* first learned edit vs bare libtorch, interleaved */
  double le[5], tl[5], lec[5], tlc[5];
  for (int i = 0; i < 5; ++i) {
    char* a[] = {(char*)self_path, "--learned", (char*)lib, (char*)clip, NULL};
    le[i] = proc_run(a, NULL, NULL, &last_cpu_ms, 0);
    lec[i] = last_cpu_ms;
    char* b[] = {(char*)self_path, "--torch", (char*)torch, NULL};
    tl[i] = proc_run(b, NULL, NULL, &last_cpu_ms, 0);
    tlc[i] = last_cpu_ms;
    if (le[i] < 0 || tl[i] < 0) failed = 1;
  }
  const double learned = proc_median(le, 5), bare = proc_median(tl, 5);
  printf("first learned edit in a process (dlopen libmeo + module + model + edit): median %.1f ms over 5\n", learned);
  printf("bare dlopen(%s, RTLD_LAZY as the module loader): median %.1f ms over 5\n", torch, bare);
  printf("difference: %.1f ms (target <= 150 ms)\n", learned - bare);
  printf("  CPU time of the whole processes (all threads): learned edit %.1f ms, bare libtorch %.1f ms\n",
         proc_median(lec, 5), proc_median(tlc, 5));
  failed |= learned - bare > 150;
  printf("load bench: %s\n", failed ? "a target missed or a run failed" : "all targets met");
  return failed;
}
