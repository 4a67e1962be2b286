"""The README's Python example runs as written."""

import re


def test_readme_example_runs(root, capsys):
    text = (root / "README.md").read_text()
    section = text[text.index("## Python\n"):]
    section = section[: section.index("\n## ", 1)]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "no Python example in the README's Python section"
    namespace = {}
    exec(compile(blocks[0], "README.md (Python example)", "exec"), namespace)
    out = capsys.readouterr().out
    assert "guidance.h" in out  # the ScenarioError's message was printed
    assert namespace["report"]["laws"][1]["law"] == "spiral_in"
    assert namespace["u"].shape == (33, 33)
