"""Beyond-the-paper studies: each module has run(out_dir, quick=False) -> Markdown."""
