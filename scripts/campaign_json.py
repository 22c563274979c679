"""What the campaign scripts share: a summary.json's numbers, each under its path
("/FF2-ASR/dr/mean", "/sets[3]")."""


def leaves(node, path=""):
    """Every number of a JSON tree as (path, value), booleans left out."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, f"{path}/{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{path}[{i}]")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path, float(node)
