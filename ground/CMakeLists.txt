# ground: see README.md
