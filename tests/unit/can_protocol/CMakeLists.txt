# tests for can_protocol
