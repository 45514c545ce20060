# tests for bdot
