# tests for tools/
