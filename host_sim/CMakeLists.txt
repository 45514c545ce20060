# host_sim: see README.md
