# tests for perception
