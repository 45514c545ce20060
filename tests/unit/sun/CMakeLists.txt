# tests for estimation/sun
