"""What Case.scatter needs besides the core (docs/python.md, "Material scatter"): the request
as the command line's --vary texts."""

import collections.abc
import numbers


def _expect(name, value, kind):
    if isinstance(value, bool) or not isinstance(value, kind):
        raise TypeError(f"{name}: expected {kind.__name__}, got {type(value).__name__}")
    return value


def vary_texts(vary):
    """The command line's --vary texts, KEY=DIST, from a dict {key: (distribution, a, b)} or
    {key: "distribution:a:b"}, or a list of such texts. A number is written as repr writes it:
    the shortest text that reads back to the same double, which is what the core's reader gets."""
    if isinstance(vary, str):
        raise TypeError("vary: expected a dict {key: (distribution, a, b)} or a list of \"KEY=DIST\", got str")
    if not isinstance(vary, collections.abc.Mapping):
        return [_expect("vary", text, str) for text in vary]
    texts = []
    for key, dist in vary.items():
        _expect("vary", key, str)
        if not isinstance(dist, str):
            if isinstance(dist, (bytes, collections.abc.Mapping)) or not isinstance(dist, collections.abc.Sequence) \
                    or len(dist) != 3 or not isinstance(dist[0], str):
                raise TypeError(f"vary: {key}: expected (distribution, a, b) or \"distribution:a:b\", got {dist!r}")
            values = [_expect(f"vary: {key}", x, numbers.Real) for x in dist[1:]]
            dist = ":".join([dist[0]] + [repr(float(x)) for x in values])
        texts.append(f"{key}={dist}")
    return texts
