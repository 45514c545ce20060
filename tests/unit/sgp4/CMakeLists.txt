# tests for estimation/sgp4
