# The consumer's view, typed as the README tells a user to type it.
