# board-side tests: see README.md
