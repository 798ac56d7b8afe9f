# tests of the edmd module (added by its author)
