# tests for estimation/frames
