"""The benchmarks of make bench (bench_*.py, run as scripts) and the test that runs them in quick mode."""
