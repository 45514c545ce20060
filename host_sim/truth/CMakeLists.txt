# host_sim/truth
