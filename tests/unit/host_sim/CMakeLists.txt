# tests for host_sim
