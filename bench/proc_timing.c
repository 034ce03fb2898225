/* proc_timing (docs/BENCHMARKS.md): see proc_timing.h. */
#define _GNU_SOURCE
#include "proc_timing.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

double proc_now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int cmp_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

double proc_median(double* v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double proc_run(char* const argv[], double* wall_ms, long* rss_kb, double* cpu_ms, int quiet) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  const double t0 = proc_now_ms();
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fd[1], 1);
    if (quiet) {
      FILE* null = freopen("/dev/null", "w", stderr);
      (void)null;
    }
    close(fd[0]);
    execv(argv[0], argv);
    _exit(127);
  }
  close(fd[1]);
  char buf[256] = {0};
  size_t got = 0;
  ssize_t n;
  while ((n = read(fd[0], buf + got, sizeof buf - 1 - got)) > 0) {
    got += (size_t)n;
    if (got == sizeof buf - 1) got = 0; /* keep reading; only the start of a short reply matters */
  }
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  if (wall_ms) *wall_ms = proc_now_ms() - t0;
  if (rss_kb) *rss_kb = ru.ru_maxrss;
  if (cpu_ms)
    *cpu_ms = (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return atof(buf);
}

void proc_print_load(void) {
  FILE* load = fopen("/proc/loadavg", "r");
  char avg[128] = "?";
  if (load && fgets(avg, sizeof avg, load)) avg[strcspn(avg, "\n")] = 0;
  if (load) fclose(load);
  printf("load average at the start: %s (wall times grow with it; CPU times much less)\n", avg);
}
