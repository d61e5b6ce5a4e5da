"""paper.md's sections, one module each; each returns its Markdown as a list of strings."""
