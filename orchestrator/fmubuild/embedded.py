"""The embedded back end: flat model -> C and modelDescription.xml -> FMU, with only registry packages."""
from __future__ import annotations

import hashlib
import uuid
from pathlib import Path

from .codegen import generate_model_c
from .frontend import FlatModel
from .layout import make_layout
from .model_description import model_description_xml
from .package import compile_shared_library, write_fmu
from .solve import Loop, solve_blocks
from .structure import sort_equations


def generate_sources(flat: FlatModel, model_identifier: str) -> tuple[str, bytes, int]:
    """(model C source, modelDescription.xml, number of algebraic loops) for a flat model.

    The GUID is derived from the generated code and description, so it changes exactly when
    the FMU's interface or equations do.
    """
    sorted_model = sort_equations(flat)
    blocks = solve_blocks(flat, sorted_model)
    layout = make_layout(flat)
    placeholder = "{00000000-0000-0000-0000-000000000000}"
    draft_c = generate_model_c(flat, layout, blocks, placeholder)
    draft_xml = model_description_xml(flat, layout, sorted_model, model_identifier, placeholder)
    digest = hashlib.sha256(draft_c.encode() + draft_xml).hexdigest()
    guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"brakebywire:{digest}")) + "}"
    n_loops = sum(isinstance(b, Loop) for b in blocks)
    return draft_c.replace(placeholder, guid), draft_xml.replace(placeholder.encode(), guid.encode()), n_loops


def compile_and_pack(model_c: str, description: bytes, model_identifier: str, class_name: str,
                     build_dir: Path, destination: Path) -> None:
    """Write model.c into ``build_dir``, compile it with the runtime and pack ``destination``."""
    build_dir.mkdir(parents=True, exist_ok=True)
    source = build_dir / "model.c"
    source.write_text(model_c)
    library = build_dir / f"{model_identifier}.so"
    compile_shared_library(source, library, class_name)
    write_fmu(destination, model_identifier, description, library)
