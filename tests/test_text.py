"""The one text cursor of the lexers (symnum._text.TextCursor): positions, matching, located errors."""

import re

import pytest
from hypothesis import given
from hypothesis import strategies as st

from symnum._text import TextCursor
from symnum.errors import InputError


def _naive_line_column(text, offset):
    before = text[:offset]
    return before.count("\n") + 1, offset - (before.rfind("\n") + 1) + 1


@given(st.text(alphabet="ab \n", max_size=40), st.data())
def test_line_and_column_agree_with_counting_newlines(text, data):
    offset = data.draw(st.integers(0, len(text)))
    assert TextCursor(text).line_column(offset) == _naive_line_column(text, offset)


def test_a_piece_of_a_file_keeps_its_place_on_its_first_line_only():
    cur = TextCursor("ab\ncd", line=7, column=12)
    assert [cur.line_column(k) for k in (0, 1, 3, 5)] == [(7, 12), (7, 13), (8, 1), (8, 3)]


def test_peek_does_not_move_match_moves_and_a_failed_match_stays():
    cur = TextCursor("abc 12")
    assert cur.peek() == "a" and cur.peek(r"[a-z]+").group() == "abc" and cur.offset == 0
    assert cur.match(re.compile(r"[a-z]+")).group() == "abc" and cur.offset == 3
    assert cur.match(r"\d") is None and cur.offset == 3
    assert cur.advance(2) == " 1" and cur.offset == 5 and not cur.at_end()
    assert cur.advance(9) == "2" and cur.at_end() and cur.peek() == ""


class _Located(InputError):
    pass


def test_error_raises_the_readers_class_at_the_cursor_or_at_an_offset():
    cur = TextCursor("x = 1\ny = ?", path="f.txt", error=_Located)
    cur.match(r"[^?]*")
    with pytest.raises(_Located) as info:
        cur.error("unexpected '?'")
    err = info.value
    assert (str(err), err.path, err.line, err.column) == ("f.txt:2:5: unexpected '?'", "f.txt", 2, 5)
    assert str(cur.exception("here", offset=2)) == "f.txt:1:3: here"


def test_readers_errors_keep_their_formats_through_the_cursor():
    from symnum.proving.alphageometry.reader import AGSyntaxError
    from symnum.proving.gclc import GclcError
    from symnum.proving.statement import StatementSyntaxError
    from symnum.vision.scene_model import SceneModelError

    text = "ab\n  ?"
    expected = {
        StatementSyntaxError: "t:2:3: bad",
        SceneModelError: "t:2:3: bad",
        GclcError: "t:2: bad",  # GCLC and AlphaGeometry messages name the line only
        AGSyntaxError: "t:2: bad",
    }
    for cls, message in expected.items():
        err = TextCursor(text, path="t", error=cls).exception("bad", offset=5)
        assert type(err) is cls and str(err) == message and err.line == 2


def test_the_lexers_report_the_cursors_place():
    from symnum.proving.statement import StatementSyntaxError, tokenize
    from symnum.vision.scene_model import SceneModelError
    from symnum.vision.scene_model import tokenize as scene_tokens

    with pytest.raises(StatementSyntaxError, match=r"^s.thm:4:9: unexpected character '\?'"):
        tokenize("M = mid(?A)", line=4, path="s.thm")
    with pytest.raises(SceneModelError, match=r"^m.mpl:2:3: unexpected character '\$'"):
        scene_tokens("point(p):\n  $", "m.mpl")
    tokens = scene_tokens("point(p):\n  line(l)", "m.mpl")
    assert [(t.text, t.line, t.column) for t in tokens[-5:]] == [
        ("line", 2, 3),
        ("(", 2, 7),
        ("l", 2, 8),
        (")", 2, 9),
        ("", 2, 10),
    ]
