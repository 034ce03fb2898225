"""The add-on's meo sessions, one per armature object, kept in memory while Blender runs
(docs/HOSTS.md, "Blender add-on"). The motion list shown in the panel lives on the object
(props.MeoMotionItem); a session is matched to it by an id, so after a file reload (sessions gone)
the next edit starts a new session on the action then assigned."""
import re
import uuid
from typing import Dict, List, Optional

from . import convert


class State:
    def __init__(self, meo, session, clip: "convert.Clip", rig: Optional[str] = None,
                 rig_map: Optional[str] = None, infiller: Optional[str] = None) -> None:
        self.meo = meo
        self.infiller = infiller
        self.rig = rig
        self.rig_map = rig_map
        self.session = session
        self.clips: List[convert.Clip] = [clip]  # clips[i]: how motion_i's action was read or written


_states: Dict[str, State] = {}


def new_id() -> str:
    return uuid.uuid4().hex


def get(session_id: str) -> Optional[State]:
    return _states.get(session_id)


def put(session_id: str, state: State) -> None:
    _states[session_id] = state


def drop(session_id: str) -> None:
    st = _states.pop(session_id, None)
    if st is not None:
        st.session.close()


def clear() -> None:
    for key in list(_states):
        drop(key)


def edit_from(state: State, index: int, instruction: str, context: Optional[str]):
    """Edits motion `index`. The latest motion: Session.edit. An earlier one (undo / branch): the
    instruction is translated on that motion (a scratch session on it) and the program runs on
    the main session loading motion_<index>, so the stack keeps every motion as meo's Session does."""
    s = state.session
    if index == len(s) - 1:
        return s.edit(instruction, context)
    meo = state.meo
    # Only the scratch session's program is used: the spline infill keeps its own edit cheap.
    with s.motion(index) as m, meo.Session(m, rig=state.rig, rig_map=state.rig_map, infiller="spline") as scratch:
        scratch.edit(instruction, context)
        program = scratch.program(-1)
    program = re.sub(r'load_motion\("motion_0"\)', 'load_motion("motion_%d")' % index, program)
    program = re.sub(r'save_motion\("motion_1"\)', 'save_motion("%s")' % s.next_name, program)
    return s.run(program, instruction)
