# edmd: sources of the edmd module (added by its author)
