# target benchmarks: see README.md
