"""What renders the docs' numeric tables from the committed results (:mod:`.tables`); no rule
runs it."""
