# tests for estimation/time
