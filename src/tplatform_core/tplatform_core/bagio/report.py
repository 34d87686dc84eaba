"""Errors and problem reports of the bag readers (no rclpy, no rosbags)."""
from __future__ import annotations

import warnings
from pathlib import Path


class BagError(RuntimeError):
    """A bag that cannot be read or written; the message says which and why."""


class BagWarning(UserWarning):
    """Messages of a bag were skipped (the warning says which and why)."""


class Reporter:
    """Collects what a reader skipped or found damaged, for a ``problems`` list or warnings.

    With a list, every report is appended to it. Without one, skipped messages and notes
    become a :class:`BagWarning` (the first skip per topic) and damage a :class:`BagError`
    raised by :meth:`finish`, i.e. after the messages that could be read.
    """

    def __init__(self, path: Path, problems: list[str] | None) -> None:
        self.path = path
        self.problems = problems
        self._skipped: dict[str, int] = {}
        self._damage: str | None = None

    def _say(self, text: str) -> None:
        if self.problems is not None:
            self.problems.append(text)
        else:
            # stacklevel 4: the caller of the reader generator, not this module.
            warnings.warn(text, BagWarning, stacklevel=4)

    def skipped(self, topic: str, msgtype: str, exc: BaseException) -> None:
        """One message of ``topic`` could not be decoded (reported once per topic)."""
        first = topic not in self._skipped
        self._skipped[topic] = self._skipped.get(topic, 0) + 1
        if first:
            self._say(f'bag {self.path}: messages of {topic} ({msgtype}) cannot be decoded, '
                      f'skipped: {type(exc).__name__}: {exc}')

    def note(self, text: str) -> None:
        """A problem that lost nothing (the messages were read another way)."""
        self._say(f'bag {self.path}: {text}')

    def damaged(self, text: str) -> None:
        """The file cannot be read past this point; reported by :meth:`finish`."""
        self._damage = f'cannot read bag {self.path}: damaged: {text}'

    def finish(self) -> None:
        """Report the skip counts and the damage (BagError without a ``problems`` list)."""
        if self.problems is not None:
            for topic, n in self._skipped.items():
                self.problems.append(f'bag {self.path}: {n} messages of {topic} skipped')
            if self._damage:
                self.problems.append(self._damage)
        elif self._damage:
            raise BagError(self._damage)
