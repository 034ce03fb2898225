/* The yardstick of startup_bench (docs/BENCHMARKS.md, "Start-up"): a C program that does nothing. */
int main(void) { return 0; }
