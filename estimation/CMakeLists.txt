# estimation: see README.md
