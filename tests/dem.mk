# tests of the dem module (added by its author)
