/* proc_timing: timing whole processes for the benchmarks that start programs (load_bench,
 * startup_bench; docs/BENCHMARKS.md). A child's wall time is taken around fork, exec and wait. */
#ifndef MEO_BENCH_PROC_TIMING_H
#define MEO_BENCH_PROC_TIMING_H

/* Milliseconds on the monotonic clock. */
double proc_now_ms(void);

/* The median of v[0..n) (sorts v). */
double proc_median(double* v, int n);

/* Runs argv (stdout captured, stderr to /dev/null when quiet). Returns the number the child printed
 * on stdout (atof), or -1 when it did not exit 0. *wall_ms, *rss_kb and *cpu_ms when not NULL. */
double proc_run(char* const argv[], double* wall_ms, long* rss_kb, double* cpu_ms, int quiet);

/* "load average at the start: ..." on stdout (wall times grow with the load). */
void proc_print_load(void);

#endif
