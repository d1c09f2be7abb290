"""The reactions files in systems/ are what jsbchute.coupling.reactions writes."""

import pytest
from jsbchute.coupling.reactions import REACTIONS_FILES, SLOTS, reactions_xml
from jsbchute.coupling.scripts import jsbsim_root


@pytest.mark.parametrize("slots, name", REACTIONS_FILES.items())
def test_the_reactions_files_are_the_generators(slots, name):
    path = jsbsim_root() / "systems" / name
    assert path.read_text() == reactions_xml(slots), (
        f"systems/{name} is stale: run python -m jsbchute.coupling.reactions in the root, which writes them all")


@pytest.mark.parametrize("slots", REACTIONS_FILES)
def test_a_file_declares_its_slots_and_no_more(slots):
    text = reactions_xml(slots)
    for k in range(1, slots + 1):
        assert f"parachutes/slot-{k}/inflating" in text and f"parachutes/slot-{k}/drag-area-ft2" in text
    assert f"parachutes/slot-{slots + 1}/" not in text
    assert max(REACTIONS_FILES) == SLOTS
