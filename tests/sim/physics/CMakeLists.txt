# tests/sim/physics
