"""The joint tree below the wrist: parents, children, chains and rigid bodies (links joined by fixed joints)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ._types import Joint


@dataclass(frozen=True)
class LinkTree:
    """The joint tree below the wrist: which joints hang below which link."""

    children: dict[str, list[Joint]]
    """Link name -> the joints that have it as parent, in file order."""
    parent_joint: dict[str, Joint]
    """Link name -> the joint that has it as child (the wrist has none)."""

    @staticmethod
    def of(joints: Sequence[Joint]) -> LinkTree:
        """The tree of ``joints``."""
        children: dict[str, list[Joint]] = {}
        parent_joint: dict[str, Joint] = {}
        for j in joints:
            children.setdefault(j.parent, []).append(j)
            parent_joint[j.child] = j
        return LinkTree(children, parent_joint)

    def below(self, link: str) -> set[str]:
        """``link`` and every link below it."""
        below = {link}
        stack = [link]
        while stack:
            for j in self.children.get(stack.pop(), []):
                below.add(j.child)
                stack.append(j.child)
        return below

    def ancestors(self, link: str) -> list[str]:
        """The links above ``link``, nearest first, ending at the wrist."""
        out = []
        while link in self.parent_joint:
            link = self.parent_joint[link].parent
            out.append(link)
        return out

    def moves(self, link: str) -> bool:
        """Whether a movable joint lies between the wrist and ``link``."""
        chain = [link, *self.ancestors(link)[:-1]]
        return any(self.parent_joint[x].movable for x in chain if x in self.parent_joint)

    def rigid_body(self, link: str) -> set[str]:
        """``link`` and every link joined to it by fixed joints only (above and below): one rigid body."""
        body, stack = {link}, [link]
        while stack:
            node = stack.pop()
            near = [j.child for j in self.children.get(node, []) if not j.movable]
            up = self.parent_joint.get(node)
            if up is not None and not up.movable:
                near.append(up.parent)
            for other in near:
                if other not in body:
                    body.add(other)
                    stack.append(other)
        return body

    def path_to_body(self, tip: str, body: set[str] | frozenset[str]) -> list[Joint]:
        """The joints on the chain from the first link of ``body`` above ``tip`` down to ``tip``, body side
        first (the whole chain from the wrist when no link of ``body`` is above ``tip``)."""
        out, node = [], tip
        while node not in body and node in self.parent_joint:
            out.append(self.parent_joint[node])
            node = self.parent_joint[node].parent
        return out[::-1]
