# drivers: see README.md
