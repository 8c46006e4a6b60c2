# tests for recovery/
