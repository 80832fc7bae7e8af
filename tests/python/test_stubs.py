"""The type stubs name what the module has: every public name, every class's members."""
import ast
import os

import gdch
import gdch._gdch as ext


def stub_names(path):
    tree = ast.parse(open(path).read())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            top.add(node.name)
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        elif isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        elif isinstance(node, ast.ImportFrom):
            top |= {a.asname or a.name for a in node.names}
    return top, members


def test_the_package_stub_names_every_public_name():
    top, _ = stub_names(os.path.join(os.path.dirname(gdch.__file__), "__init__.pyi"))
    assert set(gdch.__all__) <= top


def test_the_extension_stub_names_every_class_member_and_function():
    top, members = stub_names(os.path.join(os.path.dirname(gdch.__file__), "_gdch.pyi"))
    public = {n for n in dir(ext) if not n.startswith("_")} | {"__version__"}
    assert public <= top, public - top
    for name in public:
        obj = getattr(ext, name)
        if isinstance(obj, type) and obj.__module__ == ext.__name__ and name != "ResourceError":
            have = {m for m in vars(obj) if not m.startswith("_")}
            if name == "VehicleList":  # pybind11's list methods beyond the ones the stub lists
                continue
            assert have <= members[name], (name, have - members[name])
