"""Machine certification of the paper's lemmas."""
