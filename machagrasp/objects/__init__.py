"""Objects to grasp: loading and repairing meshes, sampling point clouds, convex decomposition, procedural shapes.

Every object lives in its **object frame**: metres, origin at the area-weighted surface centroid (the centroid
of its point cloud), the source's axes. Objects are named by ids (``procedural:<family>:<seed>``,
``mesh:<path>[@<scale>]``) from which :func:`object_from_id` rebuilds them. One resolver,
:func:`resolve_object`, turns every accepted spelling (a demo name, a mesh path or an id) into an object;
:func:`load_object` and :func:`object_from_id` go through it.
"""

from . import procedural as procedural
from ._convex import ConvexDecompositionConfig as ConvexDecompositionConfig
from ._convex import convex_cache_path as convex_cache_path
from ._demo import MESH_EXTENSIONS as MESH_EXTENSIONS
from ._demo import demo_objects_dir as demo_objects_dir
from ._demo import list_demo_objects as list_demo_objects
from ._ids import SHARED_TOKEN as SHARED_TOKEN
from ._ids import MeshId as MeshId
from ._ids import ProceduralId as ProceduralId
from ._ids import UploadId as UploadId
from ._ids import is_object_id as is_object_id
from ._ids import mesh_id as mesh_id
from ._ids import parse_object_id as parse_object_id
from ._ids import procedural_id as procedural_id
from ._ids import resolve_mesh_path as resolve_mesh_path
from ._loading import load_object_bytes as load_object_bytes
from ._model import ObjectModel as ObjectModel
from ._model import surface_centroid as surface_centroid
from ._pack import pack_objects as pack_objects
from ._resolve import load_object as load_object
from ._resolve import object_from_id as object_from_id
from ._resolve import resolve_object as resolve_object
from ._sampling import sample_surface as sample_surface
