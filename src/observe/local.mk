# observe: sources of the observe module (added by its author)
