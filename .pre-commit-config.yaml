# The same gates as scripts/test.sh, as local hooks (no network): the tools are those the
# tests install (pip install ".[test]" brings ruff and mypy; clang-format comes from the
# distribution, Debian's clang-format 14). Install with:  pre-commit install
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: ruff check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: ruff-format
        name: ruff format --check
        entry: ruff format --check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: mypy
        name: mypy (the package, with the committed stubs)
        entry: mypy
        language: system
        pass_filenames: false
        types_or: [python, pyi]
      - id: clang-format
        name: clang-format --dry-run --Werror
        entry: clang-format --dry-run --Werror
        language: system
        types_or: [c++, c]
