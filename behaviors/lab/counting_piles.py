"""The counting bench's default pile size, shared by the bench and its report.

:mod:`behaviors.lab.counting` builds piles of 1..``largest`` garments;
:mod:`behaviors.lab.counting_report` names the size when it is not the
default (and takes the default for figures saved before ``--largest``).  Here
so that the report need not import the bench (which imports the report).
"""

from __future__ import annotations

#: The largest pile the bench builds by default, garments (its scenario's five and a sixth).
MAX_PILE = 6
