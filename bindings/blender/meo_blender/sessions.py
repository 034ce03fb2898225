"""The add-on's meo sessions, one per armature object, kept in memory while Blender runs
(docs/HOSTS.md, "Blender add-on"). The motion list shown in the panel lives on the object
(props.MeoMotionItem); a session is matched to it by an id, so after a file reload (sessions gone)
the next edit starts a new session on the action then assigned."""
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
    """Edits motion `index`: the latest continues the conversation; an earlier one (undo / branch)
    starts the edit from it (meo's Session.edit(start=index): the instruction is read on that motion
    and its history, the result is the next motion, and the stack keeps every motion)."""
    return state.session.edit(instruction, context, start=index)
