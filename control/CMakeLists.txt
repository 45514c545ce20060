# control: see README.md
