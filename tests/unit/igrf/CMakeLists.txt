# tests for estimation/igrf
