# tests of the kinetic module (added by its author)
