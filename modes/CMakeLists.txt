# modes: see README.md
