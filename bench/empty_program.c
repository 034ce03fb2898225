/* The yardstick of startup_bench (docs/BENCHMARKS.md, "Start-up and whole commands"): a C program that does nothing. */
int main(void) { return 0; }
