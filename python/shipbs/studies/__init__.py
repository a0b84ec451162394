"""Studies beyond the paper: each module has run(out_dir, quick) -> Markdown (HELPERS.md)."""
