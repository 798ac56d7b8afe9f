# reproduce targets for the transport figures (added by their author)
