# reproduce targets for the simulation figures (added by their author)
