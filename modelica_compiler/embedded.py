"""The embedded back end: flat model -> C and modelDescription.xml -> FMU, with only registry packages."""
from __future__ import annotations

import hashlib
import shutil
import uuid
from pathlib import Path

from modelica_compiler.codegen import generate_model_c
from modelica_compiler.documentation import index_html
from modelica_compiler.frontend import FlatModel
from modelica_compiler.initialization import discrete_unknowns, initialization
from modelica_compiler.layout import make_layout
from modelica_compiler.metadata import generation_time, stamp_generation_time
from modelica_compiler.model_description import model_description_xml
from modelica_compiler.package import compile_binary, write_fmu
from modelica_compiler.platforms import Platform
from modelica_compiler.producer import DEFAULT_PRODUCER, Producer
from modelica_compiler.sources import stage_sources
from modelica_compiler.solve import Loop, solve_blocks
from modelica_compiler.structure import sort_equations


def generate_sources(flat: FlatModel, model_identifier: str,
                     producer: Producer = DEFAULT_PRODUCER) -> tuple[str, bytes, int]:
    """(model C source, modelDescription.xml, number of algebraic loops) for a flat model.

    The GUID is derived from the generated code and description, so it changes exactly when
    the FMU's interface or equations do.
    """
    sorted_model = sort_equations(flat)
    blocks = solve_blocks(flat.class_name, flat.equations, sorted_model.blocks, discrete_unknowns(flat))
    init = initialization(flat)
    layout = make_layout(flat, init)
    placeholder = "{00000000-0000-0000-0000-000000000000}"
    draft_c = generate_model_c(flat, layout, blocks, placeholder, init)
    draft_xml = model_description_xml(flat, layout, sorted_model, model_identifier, placeholder, producer)
    digest = hashlib.sha256(draft_c.encode() + draft_xml).hexdigest()
    guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"{producer.name}:{digest}")) + "}"
    n_loops = sum(isinstance(b, Loop) for b in blocks)
    return draft_c.replace(placeholder, guid), draft_xml.replace(placeholder.encode(), guid.encode()), n_loops


def compile_and_pack(model_c: str, description: bytes, model_identifier: str, class_name: str,
                     build_dir: Path, destination: Path, platforms: tuple[Platform, ...],
                     producer: Producer = DEFAULT_PRODUCER) -> None:
    """Stage sources/ in ``build_dir``, compile it for each platform and pack ``destination``."""
    sources_dir = build_dir / "sources"
    if sources_dir.exists():
        shutil.rmtree(sources_dir)
    stage_sources(sources_dir, model_identifier, model_c)
    binaries = {}
    for platform in platforms:
        library = build_dir / platform.name / f"{model_identifier}{platform.extension}"
        library.parent.mkdir(parents=True, exist_ok=True)
        compile_binary(platform, sources_dir, model_identifier, library, class_name)
        binaries[platform.name] = library
    stamped = stamp_generation_time(description, generation_time())
    write_fmu(destination, stamped, binaries, sources_dir, index_html(stamped, [p.name for p in platforms], producer))
