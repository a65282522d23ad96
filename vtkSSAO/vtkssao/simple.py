# SPDX-License-Identifier: BSD-3-Clause
"""A few functions for the common case, in the style of ParaView's ``simple`` module.

    from vtkssao import simple
    simple.load("part.stl")
    simple.show(color=(0.8, 0.8, 0.9))
    simple.ambient_occlusion(intensity=1.5)
    simple.camera(azimuth=30, elevation=20)
    simple.screenshot("part.png", size=(1280, 720))

There is one active view (renderer, render window, vtkSSAORenderPass), made on first use;
``get_view()`` returns it for everything the functions do not cover, e.g.
``get_view().ssao.SetAOColor(0.1, 0.1, 0.3)``. ``reset_session()`` starts over.
"""
import ctypes
import errno
import importlib
import math
import numbers
import os
import re
import select
import signal
import stat
import sys
import tempfile
import time
import warnings

import numpy as np

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (OpenGL factory overrides)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingFreeType  # noqa: F401
from vtkmodules.vtkCommonCore import (vtkLogger, vtkLookupTable, vtkOutputWindow, vtkSMPTools,
                                      vtkStringOutputWindow, vtkVersion)
from vtkmodules.vtkCommonDataModel import vtkDataSet, vtkMolecule, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter)

from . import meshcheck
from . import vtkSSAO as vtkssao_module
from .vtkSSAO import vtkSSAORenderPass

# Names of the pass's ambient-occlusion estimators and quality levels, in the order of its
# enum values (vtkSSAORenderPass.Hemisphere, .Horizon, .VisibilityBitmask; .Low, .Medium,
# .High, .Ultra): METHODS[ssao.GetMethod()] names the method in use.
METHODS = ("hemisphere", "horizon", "bitmask")
QUALITIES = ("low", "medium", "high", "ultra")
# Deprecated (ambient_occlusion's denoiser argument, kept for one release): the pass always
# uses the bilateral denoiser now.
DENOISERS = ("box", "bilateral")

# Control points (position in [0, 1], r, g, b) of the colour maps offered by name.
COLORMAPS = {
    "viridis": ((0.0, 0.267, 0.005, 0.329), (0.25, 0.229, 0.322, 0.546),
                (0.5, 0.128, 0.567, 0.551), (0.75, 0.369, 0.789, 0.383),
                (1.0, 0.993, 0.906, 0.144)),
    "coolwarm": ((0.0, 0.230, 0.299, 0.754), (0.5, 0.865, 0.865, 0.865),
                 (1.0, 0.706, 0.016, 0.150)),
    "gray": ((0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0)),
    "rainbow": ((0.0, 0.0, 0.0, 1.0), (0.25, 0.0, 1.0, 1.0), (0.5, 0.0, 1.0, 0.0),
                (0.75, 1.0, 1.0, 0.0), (1.0, 1.0, 0.0, 0.0)),
}

# Default look of the active view and of show().
BACKGROUND = (0.32, 0.34, 0.43)
SURFACE_COLOR = (0.85, 0.85, 0.85)
COLORMAP = "viridis"

# The largest window side accepted before the OpenGL context is asked (X11 window coordinates
# are 16-bit); the context's own limit, usually lower, is maximum_size(). vtkssao-render's
# --size is checked against both.
SIZE_LIMIT = 32767
# The size of the one frame maximum_size() renders to learn the context's limit.
PROBE_SIZE = (8, 8)

# The readers load() uses, by file ending: (module, class, output port holding the data, note).
# The one table of formats: load(), its error message, FORMATS and vtkssao-render's help read it.
READERS = {
    ".ply": ("vtkmodules.vtkIOPLY", "vtkPLYReader", 0, ""),
    ".stl": ("vtkmodules.vtkIOGeometry", "vtkSTLReader", 0, ""),
    ".obj": ("vtkmodules.vtkIOGeometry", "vtkOBJReader", 0, ""),
    ".vtp": ("vtkmodules.vtkIOXML", "vtkXMLPolyDataReader", 0, ""),
    ".vtu": ("vtkmodules.vtkIOXML", "vtkXMLUnstructuredGridReader", 0, ""),
    ".vtk": ("vtkmodules.vtkIOLegacy", "vtkGenericDataObjectReader", 0, ""),
    # output 1 is the vtkMolecule
    ".pdb": ("vtkmodules.vtkIOChemistry", "vtkPDBReader", 1, "shown with vtkMoleculeMapper"),
}
# Formats whose VTK readers (or the surface filter after them) crash on some broken files
# that meshcheck does not validate before the read: legacy cell arrays whose size lies,
# polyhedron face lists that run short, XML appended data declaring huge counts (segfaults,
# aborts, bad_alloc), PDB fields that do not parse (VTK 9.6's reader asserts: an abort).
# load() reads them once in a child process first (_read_isolated), then again itself. PLY,
# STL and OBJ are validated before VTK reads them (meshcheck.check_file).
ISOLATED_FORMATS = (".vtk", ".vtu", ".vtp", ".pdb")
# The isolated read's time limit: a + size / b seconds (b bytes a second, several times
# slower than VTK reads these formats, docs/load-cost.md; some broken files make it read for
# minutes)
READ_TIME_LIMIT = (20.0, 1e7)
# prctl's option: the signal a process gets when its parent dies (linux/prctl.h)
PR_SET_PDEATHSIG = 1
# what the isolated read's child reports once the file is read
READ_DONE = b"read\n"
# File endings read by load(), with the VTK reader used for each (in words).
FORMATS = {ext: f"{name} ({module})" + (f", {note}" if note else "")
           for ext, (module, name, _, note) in READERS.items()}


# The window classes of VTK builds that render offscreen only (OSMesa, EGL): no interactive
# window there.
OFFSCREEN_ONLY_WINDOWS = ("vtkOSOpenGLRenderWindow", "vtkEGLRenderWindow")
# From VTK 9.4 on vtkRenderWindow() picks its class at run time (as vtkSSAOCompat.h's
# VTKSSAO_VTK_WINDOW_AT_RUN_TIME says in C++): X where a display opens, else EGL, else OSMesa,
# which it returns even when libOSMesa cannot be loaded (it then crashes on the first render).
VTK_WINDOW_AT_RUN_TIME = (vtkVersion.GetVTKMajorVersion(), vtkVersion.GetVTKMinorVersion()) >= (9, 4)
# The names VTK loads libOSMesa by (vtkOSOpenGLRenderWindow.cxx, Linux)
OSMESA_LIBRARIES = ("libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so")
WHAT_TO_DO = ("Run under a virtual X server, e.g. xvfb-run -a -s \"-screen 0 1280x1024x24\" "
              "COMMAND, or use a VTK built with EGL or OSMesa, which renders without a display")


class DisplayError(OSError):
    """No X display to render with, for a VTK that renders through X11."""


def check_display(window):
    """Raises DisplayError when `window` (a vtkRenderWindow) renders through X11 and no X
    display can be opened (DISPLAY unset, or a server that is gone or refuses us): VTK would
    print "bad X server connection" and abort the process. A VTK built with EGL or OSMesa has
    another window class and needs no display: nothing is checked then. The display is
    opened with libX11's XOpenDisplay and closed again."""
    if not window.IsA("vtkXOpenGLRenderWindow"):
        return
    try:
        x11 = ctypes.CDLL("libX11.so.6")
    except OSError:
        return  # not loadable here: leave it to VTK, which links it
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = x11.XOpenDisplay(None)
    if not display:
        raise DisplayError(f"{_no_display()}: this VTK renders through X11 "
                           f"({window.GetClassName()}). {WHAT_TO_DO}")
    x11.XCloseDisplay(display)


def _no_display():
    name = os.environ.get("DISPLAY")
    return f"cannot open the X display '{name}'" if name else "no X display (DISPLAY is not set)"


def _osmesa_loads():
    for name in OSMESA_LIBRARIES:
        try:
            ctypes.CDLL(name)
            return True
        except OSError:
            pass
    return False


def _check_run_time_window(window, interactive):
    """VTK >= 9.4 (VTK_WINDOW_AT_RUN_TIME): vtkRenderWindow() gave `window` without a
    display (or with none that opens). Raises DisplayError where it cannot render, or where an
    interactive window was asked for and VTK could have opened one with a display."""
    name = window.GetClassName()
    has_x = hasattr(vtkmodules.vtkRenderingOpenGL2, "vtkXOpenGLRenderWindow")
    if name == "vtkOSOpenGLRenderWindow" and not _osmesa_loads():
        raise DisplayError(f"{_no_display() if has_x else 'no window system'}, and neither EGL "
                           f"nor OSMesa can render without one (no EGL device; "
                           f"{OSMESA_LIBRARIES[0]} not found). {WHAT_TO_DO}")
    if interactive and name in OFFSCREEN_ONLY_WINDOWS and has_x:
        raise DisplayError(f"{_no_display()}: an interactive window needs one (without it this "
                           f"VTK renders offscreen only, through {name}). {WHAT_TO_DO}")


def new_render_window(interactive=False):
    """A render window that can render here. VTK's own (vtkRenderWindow()) where it can: with
    an X display, on a VTK built with OSMesa or EGL, or from VTK 9.4 on through its own EGL
    fallback. On a VTK before 9.4 built for X11 only with no X display, unless `interactive`
    (an event loop needs a display), vtkSSAOHeadlessRenderWindow: an EGL context on Mesa's
    surfaceless platform, rendering offscreen. Raises DisplayError (see check_display) when
    none can render."""
    window = vtkRenderWindow()
    if VTK_WINDOW_AT_RUN_TIME and not window.IsA("vtkXOpenGLRenderWindow"):
        _check_run_time_window(window, interactive)
    if interactive and window.GetClassName() in OFFSCREEN_ONLY_WINDOWS:
        raise DisplayError(f"this VTK renders offscreen only ({window.GetClassName()}): an "
                           "interactive window needs a VTK built for a window system (X11)")
    try:
        check_display(window)
        return window
    except DisplayError as error:
        if interactive or not hasattr(vtkssao_module, "vtkSSAOHeadlessRenderWindow"):
            raise
        headless = vtkssao_module.vtkSSAOHeadlessRenderWindow()
        if not headless.CreateContext():
            raise DisplayError(f"{error} (rendering without a display through EGL failed "
                               f"too: {headless.GetContextError()})") from None
        return headless


class View:
    """The active view: renderer, offscreen-capable window and the AO pass. The window is
    new_render_window()'s: it raises DisplayError when no window can render."""

    def __init__(self, interactive=False):
        self.window = new_render_window(interactive)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*BACKGROUND)
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(800, 600)
        # The AO pass renders into its own single-sample G-buffer: without multisampling the
        # images with and without AO differ only by the AO.
        self.window.SetMultiSamples(0)
        self.ssao = vtkSSAORenderPass()
        self.renderer.SetPass(self.ssao)
        self.data = None
        self.checked = None  # the data load() or show() has checked (meshcheck.check_mesh)
        self.actors = []


_view = None


def headless_window_class():
    """The class new_render_window() renders with where no X display opens: the module's
    vtkSSAOHeadlessRenderWindow where it is built (an X11-only VTK before 9.4), VTK's own
    vtkEGLRenderWindow from 9.4 on (on an X11 build with EGL), else None (VTK renders without a
    display by itself, or cannot)."""
    if hasattr(vtkssao_module, "vtkSSAOHeadlessRenderWindow"):
        return "vtkSSAOHeadlessRenderWindow"
    if VTK_WINDOW_AT_RUN_TIME and hasattr(vtkmodules.vtkRenderingOpenGL2, "vtkEGLRenderWindow"):
        return "vtkEGLRenderWindow"
    return None


def get_view(interactive=False):
    """The active View, made on first use; `interactive`: for an event loop, which needs a
    display (see new_render_window)."""
    global _view
    if _view is None:
        _view = View(interactive)
    return _view


def reset_session():
    """Forget the active view; the next call makes a new one."""
    global _view
    if _view is not None:
        _view.window.Finalize()
    _view = None


def _reader_for(path):
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        raise ValueError(f"unknown file format '{ext or path}': supported are "
                         + ", ".join(sorted(READERS)))
    module, name, port, _ = READERS[ext]
    return getattr(importlib.import_module(module), name)(), port


class _ErrorCatcher:
    """Collects the error messages a VTK reader reports instead of printing them."""

    def __init__(self, obj):
        self.messages = []
        self._obj = obj
        self._tag = obj.AddObserver("ErrorEvent", self)

    CallDataType = "string0"  # VTK passes the error message as a string

    def __call__(self, caller, event, data=None):
        if isinstance(data, bytes):  # (a message quoting a file's bytes that are not UTF-8)
            data = data.decode("utf-8", errors="replace")
        self.messages.append(str(data) if data else "unknown error")

    def remove(self):
        self._obj.RemoveObserver(self._tag)

    def problem(self, reader):
        """What the messages say, without VTK's source location and object address: the
        text after "vtkClass (0x...): " of the first that has it (not the executive's
        "returned failure for request"), else that `reader` failed."""
        for message in self.messages:
            for line in message.splitlines():
                found = re.match(r"\s*vtk\w+ \(0x[0-9a-fA-F]+\): (.+)", line)
                if found and "returned failure for request" not in line:
                    return found.group(1).strip()
        # a message of no object (VTK's "Generic Warning"): its text after the source line
        for message in self.messages:
            lines = [line.strip() for line in message.splitlines()[1:] if line.strip()]
            if lines and not re.match(r"vtk\w+ \(0x", lines[0]):
                return lines[0]
        return f"{reader.GetClassName()} failed (not a valid {_format_of(reader)} file?)"


class _OutputCatcher:
    """Collects, while a file is read, what VTK objects report through the output window and
    the logger: the readers that vtkGenericDataObjectReader makes inside (legacy STRUCTURED_POINTS,
    RECTILINEAR_GRID, ...) have no observer of ours, and their errors would only be printed
    while the read is taken as a success. Their warnings are printed again afterwards."""

    def __enter__(self):
        self._window = vtkStringOutputWindow()
        self._previous = vtkOutputWindow.GetInstance()
        self._verbosity = vtkLogger.GetCurrentVerbosityCutoff()
        vtkOutputWindow.SetInstance(self._window)
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        return self

    def __exit__(self, *exc):
        vtkOutputWindow.SetInstance(self._previous)
        vtkLogger.SetStderrVerbosity(self._verbosity)
        errors = self.errors()
        for block in self._blocks():
            if block not in errors:
                print(block, file=sys.stderr)

    def _blocks(self):
        text = self._window.GetOutput()
        if isinstance(text, bytes):  # (VTK's wrapping: text that is not UTF-8, a file's bytes)
            text = text.decode("utf-8", errors="replace")
        return [b.strip() for b in text.split("\n\n") if b.strip()]

    def errors(self):
        """The errors, and the warnings that say data could not be read (the legacy reader
        warns, and goes on with what it has, when a file holds fewer values than it declares)."""
        return [b for b in self._blocks() if b.startswith("ERROR:") or "Error reading" in b
                or "Premature EOF" in b]


def _format_of(reader):
    return next(ext for ext, entry in READERS.items() if entry[1] == reader.GetClassName())


def _as_points(data):
    """A vtkPolyData of points without cells, with a vertex cell for every point."""
    from vtkmodules.vtkFiltersGeneral import vtkVertexGlyphFilter
    verts = vtkVertexGlyphFilter()
    verts.SetInputData(data)
    verts.Update()
    return verts.GetOutput()


def _read(path):
    """load()'s read of an existing, readable file: VTK's reader, its errors, and the checks of
    meshcheck before and after. Returns the data; ValueError when it is refused."""
    reader, port = _reader_for(path)
    # what VTK's readers do not check, before they read (some crash on a short file)
    meshcheck.check_file(path)
    reader.SetFileName(path)
    catcher = _ErrorCatcher(reader)
    catcher_exec = _ErrorCatcher(reader.GetExecutive())
    with _OutputCatcher() as output:
        reader.Update()
    catcher.remove()
    catcher_exec.remove()
    data = reader.GetOutputDataObject(port)
    catcher.messages += catcher_exec.messages + output.errors()
    if catcher.messages:
        # (a message may quote the file's bytes: made visible, and cut short)
        problem = "".join(c if c.isprintable() and c != "\ufffd" else "?"
                          for c in catcher.problem(reader))
        problem = problem if len(problem) <= 100 else problem[:100] + "..."
        raise ValueError(f"cannot read '{path}': {problem}")
    if isinstance(data, vtkMolecule):
        if data.GetNumberOfAtoms() == 0:
            raise ValueError(f"'{path}' contains no atoms")
        meshcheck.check_molecule(data, f"cannot read '{path}'")
    else:
        if isinstance(data, vtkPolyData) and path.lower().endswith(".ply") \
                and data.GetNumberOfCells() == 0 and data.GetNumberOfPoints() > 0:
            meshcheck.check_mesh(data, f"cannot read '{path}'")
            data = _as_points(data)
        if not isinstance(data, vtkDataSet) or data.GetNumberOfPoints() == 0 \
                or data.GetNumberOfCells() == 0:
            raise ValueError(f"'{path}' contains an empty mesh (no points or no cells)")
        # and after: every cell's point ids, finite points, some area
        meshcheck.check_mesh(data, f"cannot read '{path}'")
        if path.lower().endswith(".vtk"):
            meshcheck.check_legacy_counts(path, data, f"cannot read '{path}'")
    return data


def _surface(data):
    """The polydata show() draws for a mesh: the surface of a dataset that is not polydata,
    with point normals where it has polygons and none."""
    if not isinstance(data, vtkPolyData):
        surface = vtkDataSetSurfaceFilter()
        surface.SetInputData(data)
        surface.Update()
        data = surface.GetOutput()
    if data.GetPointData().GetNormals() is None and data.GetNumberOfPolys() > 0:
        normals = vtkPolyDataNormals()
        normals.SetInputData(data)
        normals.SplittingOff()
        normals.Update()
        data = normals.GetOutput()
    normals = data.GetPointData().GetNormals()
    if normals is not None and data.GetNumberOfPolys() + data.GetNumberOfStrips() > 0:
        # a normal of zero length (or not finite) where a polygon is drawn: a polygon that
        # overlaps itself with parts wound opposite ways has none (its vector area is 0), and
        # VTK shades it black; without point normals VTK shades every polygon flat, from its
        # own plane
        from vtkmodules.util.numpy_support import vtk_to_numpy
        used = np.concatenate([vtk_to_numpy(cells.GetConnectivityArray())
                               for cells in (data.GetPolys(), data.GetStrips())])
        length = np.linalg.norm(vtk_to_numpy(normals)[used], axis=1)
        if not (length > 1e-6).all():
            flat = vtkPolyData()
            flat.ShallowCopy(data)
            flat.GetPointData().SetNormals(None)
            data = flat
    return data


def _read_isolated(path):
    """Reads `path` as load() does, and the surface show() makes of a dataset that is not
    polydata, in a forked child process (ISOLATED_FORMATS): ValueError naming the file when
    VTK's reader or filters crash there (a signal), run out of memory or take longer than
    READ_TIME_LIMIT allows; the child's own ValueError (a refused file) as it is. Returns when
    the file reads and shows."""
    limit = READ_TIME_LIMIT[0] + os.path.getsize(path) / READ_TIME_LIMIT[1]
    page = os.sysconf("SC_PAGE_SIZE")
    memory = os.sysconf("SC_PHYS_PAGES") * page
    sys.stdout.flush()
    sys.stderr.flush()
    read_end, write_end = os.pipe()
    parent = os.getpid()
    pid = os.fork()
    if pid == 0:  # the child: nothing of it but its exit status and message reaches the user
        status = 5
        try:
            # killed with its parent (a user's Ctrl-C during a read that does not end)
            ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
            if os.getppid() != parent:
                os._exit(status)
            os.close(read_end)
            quiet = os.open(os.devnull, os.O_WRONLY)
            os.dup2(quiet, 1)
            os.dup2(quiet, 2)
            # (the parent's thread pool is not in the child: VTK's filters run sequentially;
            # an allocation beyond three quarters of the memory fails instead of swapping)
            vtkSMPTools.SetBackend("Sequential")
            import resource
            with open("/proc/self/statm") as f:
                used = int(f.read().split()[0]) * page
            resource.setrlimit(resource.RLIMIT_AS, (used + memory * 3 // 4,) * 2)
            message = b""
            try:
                data = _read(path)
                os.write(write_end, READ_DONE)  # (a crash after this is the surface filter's)
                if isinstance(data, vtkDataSet) and not isinstance(data, vtkPolyData):
                    surface = vtkDataSetSurfaceFilter()
                    surface.SetInputData(data)
                    surface.Update()
                status = 0
            except ValueError as error:
                message, status = str(error).encode(), 3
            except MemoryError:
                status = 4
            os.write(write_end, message)
        finally:
            os._exit(status)
    os.close(write_end)
    chunks = []
    deadline = time.monotonic() + limit
    with os.fdopen(read_end, "rb") as pipe:
        while True:
            left = deadline - time.monotonic()
            ready = select.select([pipe], [], [], max(left, 0.0))[0] if left > 0 else []
            if not ready:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                raise ValueError(f"cannot read '{path}': VTK's reader did not finish within "
                                 f"{limit:.0f} s (a broken file declaring more data than it "
                                 "holds?)")
            chunk = os.read(pipe.fileno(), 65536)
            if not chunk:
                break
            chunks.append(chunk)
    _, status = os.waitpid(pid, 0)
    output = b"".join(chunks)
    read = output.startswith(READ_DONE)
    output = output[len(READ_DONE):] if read else output
    what = "VTK's surface filter (vtkDataSetSurfaceFilter)" if read else \
        f"VTK's {READERS[os.path.splitext(path)[1].lower()][1]}"
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        raise ValueError(f"cannot read '{path}': {what} crashed on it ({name}): a broken file "
                         "(its counts, sizes or cells do not match what it holds)")
    code = os.WEXITSTATUS(status)
    if code == 3:
        raise ValueError(output.decode(errors="replace"))
    if code == 4:
        raise ValueError(f"cannot read '{path}': {what} ran out of memory on it (a broken file "
                         "declaring more data than it holds?)")
    if code not in (0, 5):
        raise ValueError(f"cannot read '{path}': reading it failed (exit {code})")
    # (5: another exception in the child, a bug of the checks: the parent's own read raises
    # it again, where it can be seen)


def load(path):
    """Reads a mesh or molecule file of one of FORMATS and makes it the active data. Raises
    FileNotFoundError, ValueError (unknown format, unreadable, empty, or broken: declared
    counts that do not match the file, cells referring to missing points, NaN or infinite
    coordinates, no renderable area; see meshcheck). A PLY file of vertices only is a point
    cloud: its points are shown as points. `path` is a str, bytes or os.PathLike (pathlib)."""
    try:
        path = os.fsdecode(os.fspath(path))
    except TypeError:
        raise ValueError(f"cannot read {path!r}: not a file path") from None
    try:
        os.stat(path)
    except FileNotFoundError:
        raise FileNotFoundError(f"cannot read '{path}': no such file") from None
    except (OSError, ValueError) as error:  # a name too long, a NUL in it, no permission
        shown = path if len(path) <= 120 else path[:60] + " ... " + path[-40:]
        raise ValueError(f"cannot read '{shown}': "
                         f"{getattr(error, 'strerror', None) or error}") from None
    if not os.path.isfile(path) or not os.access(path, os.R_OK):
        raise ValueError(f"cannot read '{path}': not a readable file")
    if os.path.splitext(path)[1].lower() in ISOLATED_FORMATS:
        _read_isolated(path)
    data = _read(path)
    view = get_view()
    view.data = view.checked = data
    return data


def set_active(data):
    """Makes an in-memory vtkPolyData, vtkDataSet or vtkMolecule the active data."""
    get_view().data = data
    return data


def make_lookup_table(name, scalar_range):
    """A 256-entry vtkLookupTable for one of COLORMAPS."""
    if name not in COLORMAPS:
        raise ValueError(f"unknown colormap '{name}': choose from " + ", ".join(sorted(COLORMAPS)))
    ctf = vtkColorTransferFunction()
    for x, r, g, b in COLORMAPS[name]:
        ctf.AddRGBPoint(x, r, g, b)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    for i in range(256):
        r, g, b = ctf.GetColor(i / 255.0)
        lut.SetTableValue(i, r, g, b, 1.0)
    lut.SetTableRange(*scalar_range)
    lut.Build()
    return lut


def show(data=None, color=SURFACE_COLOR, color_by=None, colormap=COLORMAP, opacity=1.0):
    """Shows `data` (default: the active data) and returns its actor. `color_by` names a point
    array to colour by through `colormap`, an array of several components (e.g. Normals) by
    its magnitude; it is refused for a molecule (coloured by element). Data not from load()
    is checked first (see meshcheck.check_mesh)."""
    view = get_view()
    data = view.data if data is None else data
    if data is None:
        raise ValueError("nothing to show: load() a file or pass data")
    if isinstance(data, vtkMolecule):
        if color_by is not None:
            raise ValueError(f"no point array '{color_by}': a molecule is coloured by element, "
                             "not by an array")
        import vtkmodules.vtkDomainsChemistryOpenGL2  # noqa: F401
        from vtkmodules.vtkDomainsChemistry import vtkMoleculeMapper
        mapper = vtkMoleculeMapper()
        mapper.SetInputData(data)
        mapper.UseBallAndStickSettings()
    else:
        if data is not view.checked:
            # no filter gets a mesh with point ids out of range or non-finite points
            meshcheck.check_mesh(data, "cannot show the data")
            view.checked = data
        data = _surface(data)
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(data)
        if color_by is not None:
            array = data.GetPointData().GetArray(color_by)
            if array is None:
                names = [data.GetPointData().GetArrayName(i)
                         for i in range(data.GetPointData().GetNumberOfArrays())]
                raise ValueError(f"no point array '{color_by}': the mesh has "
                                 + (", ".join(n for n in names if n) or "none"))
            mapper.SetScalarModeToUsePointFieldData()
            mapper.SelectColorArray(color_by)
            # an array of several components (e.g. Normals): by its magnitude, as the range
            lut = make_lookup_table(colormap, array.GetRange(-1))
            lut.SetVectorModeToMagnitude()
            mapper.SetLookupTable(lut)
            mapper.SetScalarRange(array.GetRange(-1))
            mapper.SetColorModeToMapScalars()
            mapper.ScalarVisibilityOn()
        else:
            mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    actor.GetProperty().SetOpacity(opacity)
    view.renderer.AddActor(actor)
    view.actors.append(actor)
    view.renderer.ResetCamera()
    return actor


def _quality_for_kernel_size(kernel_size):
    """The quality level whose hemisphere kernel is the smallest at least kernel_size."""
    for level, samples in enumerate((8, 16, 32)):
        if kernel_size <= samples:
            return QUALITIES[level]
    return QUALITIES[-1]


def _deprecated(argument, instead):
    warnings.warn(f"ambient_occlusion({argument}=...) is deprecated and will be removed in the "
                  f"next release: {instead}", DeprecationWarning, stacklevel=3)


def ambient_occlusion(enabled=True, radius=None, radius_fraction=None, kernel_size=None,
                      bias=None, intensity=None, blur=None, ao_only=None, method=None,
                      denoiser=None, refine=None, half_resolution=None, thickness=None,
                      depth_peeled=None, quality=None):
    """Turns ambient occlusion on or off and sets its parameters (None: leave as is; until set,
    the pass's own defaults apply, see vtkSSAORenderPass). `radius` in world units turns the
    automatic radius off; `radius_fraction` (of the scene's bounding diagonal) turns it on;
    `method` is "hemisphere", "horizon" (GTAO) or "bitmask" (visibility bitmask,
    thickness-limited occluders); `quality` is "low", "medium" (the default), "high" or
    "ultra" (samples and resolution of the estimator); `refine` = N > 0 turns progressive
    refinement on with N frames (capture() and screenshot() then render until it has
    converged), 0 turns it off. What lies behind the surfaces (solids, their slabs) the pass
    decides from the data.

    Deprecated, kept for one release with a DeprecationWarning: `kernel_size` (the quality
    level with at least that many hemisphere samples), `half_resolution` (False: "ultra", the
    level that computes every pixel), `denoiser` (always bilateral now), `thickness` and
    `depth_peeled` (ignored: the slabs follow the data). Returns the vtkSSAORenderPass."""
    if method is not None and method not in METHODS:
        raise ValueError(f"unknown AO method '{method}': choose from " + ", ".join(METHODS))
    if quality is not None and quality not in QUALITIES:
        raise ValueError(f"unknown AO quality '{quality}': choose from " + ", ".join(QUALITIES))
    if denoiser is not None and denoiser not in DENOISERS:
        raise ValueError(f"unknown denoiser '{denoiser}': choose from " + ", ".join(DENOISERS))
    if refine is not None and (int(refine) != refine or refine < 0):
        raise ValueError(f"refine wants a number of frames >= 0, not {refine!r}")
    if kernel_size is not None:
        if int(kernel_size) != kernel_size or kernel_size < 1:
            raise ValueError(f"kernel_size wants a number of samples >= 1, not {kernel_size!r}")
        _deprecated("kernel_size", "use quality (low, medium, high, ultra: 8 to 64 samples)")
        quality = quality or _quality_for_kernel_size(kernel_size)
    if half_resolution is not None:
        _deprecated("half_resolution", "use quality='ultra' for every pixel")
        if not half_resolution:
            quality = quality or "ultra"
    if denoiser is not None:
        _deprecated("denoiser", "the bilateral denoiser is always used")
    if thickness is not None:
        _deprecated("thickness", "the pass derives the occluders' thickness from the data")
    if depth_peeled is not None:
        _deprecated("depth_peeled", "the pass measures the solids' depth by itself")
    view = get_view()
    ssao = view.ssao
    view.renderer.SetPass(ssao if enabled else None)
    if method is not None:
        ssao.SetMethod(METHODS.index(method))
    if quality is not None:
        ssao.SetQuality(QUALITIES.index(quality))
    if radius is not None:
        ssao.SetRadius(radius)
    if radius_fraction is not None:
        ssao.SetRadiusFraction(radius_fraction)
        ssao.AutomaticRadiusOn()
    if bias is not None:
        ssao.SetBias(bias)
    if intensity is not None:
        ssao.SetIntensity(intensity)
    if blur is not None:
        ssao.SetBlur(bool(blur))
    if ao_only is not None:
        ssao.SetOutputMode(vtkSSAORenderPass.AmbientOcclusion if ao_only
                           else vtkSSAORenderPass.Composite)
    if refine is not None:
        ssao.SetProgressiveRefinement(refine > 0)
        if refine > 0:
            ssao.SetRefinementFrames(int(refine))
    return ssao


def camera(azimuth=0.0, elevation=0.0, zoom=1.0, parallel=False, reset=True):
    """Resets the camera to the data (unless reset=False), then turns it by azimuth and
    elevation (degrees) and zooms. Returns the vtkCamera. ValueError when an angle is not a
    finite number or zoom not a finite number > 0 (the camera is then left as it was)."""
    for name, value in (("azimuth", azimuth), ("elevation", elevation), ("zoom", zoom)):
        if (not isinstance(value, numbers.Real) or isinstance(value, bool)
                or not math.isfinite(value)):
            raise ValueError(f"camera {name} wants a finite number, not {value!r}")
    if zoom <= 0:
        raise ValueError(f"camera zoom wants a number > 0, not {zoom!r}")
    view = get_view()
    cam = view.renderer.GetActiveCamera()
    cam.SetParallelProjection(bool(parallel))
    if reset:
        view.renderer.ResetCamera()
    cam.Azimuth(azimuth)
    cam.Elevation(elevation)
    cam.OrthogonalizeViewUp()
    cam.Zoom(zoom)
    view.renderer.ResetCameraClippingRange()
    return cam


def background(color):
    """Sets the background colour (r, g, b in [0, 1])."""
    get_view().renderer.SetBackground(*color)


def check_size(size, limit=SIZE_LIMIT):
    """`size` = (width, height) as ints, when both are whole numbers in 1..limit; else raises
    ValueError saying what is wrong. vtkssao-render's --size is checked by it too."""
    try:
        w, h = size
        whole = all(isinstance(v, numbers.Real) and not isinstance(v, bool)
                    and float(v).is_integer() for v in (w, h))
    except (TypeError, ValueError):
        whole = False
    if not whole:
        raise ValueError(f"size {size!r} is not (width, height) in whole pixels")
    w, h = int(w), int(h)
    if not (1 <= w <= limit and 1 <= h <= limit):
        raise ValueError(f"size {w}x{h} outside 1x1 .. {limit}x{limit}")
    return w, h


def maximum_size():
    """The largest width and height at which the active view can render ambient occlusion:
    its OpenGL context's limit for textures, renderbuffers and viewports, as the pass reads it
    (vtkSSAORenderPass.GetMaximumViewportSize). Before the view's first frame with the pass,
    one frame of PROBE_SIZE is rendered with it to ask; the window's size and pass are then
    restored. 0 if the pass could not tell."""
    view = get_view()
    ssao = view.ssao
    if ssao.GetMaximumViewportSize() == 0:
        window, renderer = view.window, view.renderer
        used, size = renderer.GetPass(), window.GetSize()
        renderer.SetPass(ssao)
        window.SetOffScreenRendering(1)
        window.SetSize(*PROBE_SIZE)
        window.Render()
        renderer.SetPass(used)
        window.SetSize(*size)
    return ssao.GetMaximumViewportSize()


def _converge(converge):
    """Applies render()'s `converge`: True turns progressive refinement on with the pass's
    RefinementFrames, a number N > 0 with N still frames (as ambient_occlusion(refine=N));
    False and None leave the pass as it is."""
    if converge is None or converge is False:
        return
    ssao = get_view().ssao
    most = ssao.GetRefinementFramesMaxValue()
    try:
        frames = int(converge)
    except (TypeError, ValueError, OverflowError):  # (OverflowError: infinity)
        frames = None
    if converge is not True and (isinstance(converge, bool) or frames != converge
                                 or not 1 <= frames <= most):
        raise ValueError(f"converge wants True or a number of frames in 1..{most}, "
                         f"not {converge!r}")
    ssao.ProgressiveRefinementOn()
    if converge is not True:
        ssao.SetRefinementFrames(frames)


def render(size=None, converge=None):
    """Renders the active view (offscreen) at `size` = (width, height); with progressive
    refinement on, until the AO has converged. `converge` (True, or a number of still frames)
    turns refinement on first: the ray-traced refinement then renders the view until its AO
    holds that many frames of rays against the real geometry (vtkSSAORenderPass
    RayTracedRefinement). Raises ValueError, before anything is resized or rendered at that
    size, for a size check_size() refuses or one beyond maximum_size(), or a bad `converge`."""
    _converge(converge)
    view = get_view()
    if size is not None:
        w, h = check_size(size)
        limit = maximum_size()
        if limit and max(w, h) > limit:
            raise ValueError(f"size {w}x{h} exceeds {limit}x{limit}, the largest this OpenGL "
                             "context allows for textures, renderbuffers and viewports")
        view.window.SetSize(w, h)
    view.window.SetOffScreenRendering(1)
    view.window.Render()
    ssao = view.ssao
    refining = view.renderer.GetPass() is ssao and ssao.GetProgressiveRefinement()
    for _ in range(ssao.GetRefinementFrames() + 2 if refining else 0):
        if ssao.GetConverged():
            break
        view.window.Render()
    return view.window


def capture(size=None, converge=None):
    """Renders (see render() for `converge`) and returns the image as a vtkImageData
    (ValueError for a size or `converge` render() refuses)."""
    window = render(size, converge)
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    return image


def _new_file_mode(path):
    """The mode `path` keeps when it exists, else that of a new file under the umask."""
    try:
        return stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        umask = os.umask(0o022)
        os.umask(umask)
        return 0o666 & ~umask


def _output_target(path):
    """The file write_png replaces for `path`: the one a symbolic link leads to (the link
    stays a link). OSError when that is not a regular file (a device, a folder) or is
    read-only (no write permission bit: kept, as a read-only file is meant to be)."""
    target = os.path.realpath(path)
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        return target
    if not stat.S_ISREG(mode):
        raise OSError(errno.EINVAL, f"'{target}' is not a regular file")
    if not mode & 0o222:
        raise OSError(errno.EACCES, f"the file is read-only (mode {stat.S_IMODE(mode):04o}); "
                                    "not replaced")
    return target


def write_png(image, path):
    """Writes a vtkImageData to PNG atomically: a temporary file in the same folder, renamed
    once complete, so a failure never leaves a half-written image (nor touches an existing
    one). A new file's mode follows the umask; an existing file keeps its mode; a symbolic
    link stays a link to the new image; a read-only file or one that is not a regular file
    is refused. Raises OSError naming `path`."""
    tmp = None
    try:
        target = _output_target(path)
        folder = os.path.dirname(target)
        mode = _new_file_mode(target)
        fd, tmp = tempfile.mkstemp(suffix=".png", prefix=".vtkssao-", dir=folder)
        os.close(fd)
        writer = vtkPNGWriter()
        writer.SetFileName(tmp)
        writer.SetInputData(image)
        catcher = _ErrorCatcher(writer)
        writer.Write()
        catcher.remove()
        if catcher.messages or writer.GetErrorCode() != 0 or os.path.getsize(tmp) == 0:
            raise OSError("the PNG writer failed (disk full?)")
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except OSError as error:
        raise OSError(f"cannot write '{path}': {error.strerror or error}") from None
    finally:
        if tmp is not None and os.path.exists(tmp):
            os.remove(tmp)
    return path


def screenshot(path, size=None, converge=None):
    """Renders the active view (see render() for `converge`: True for the converged,
    ray-traced AO) and writes it to a PNG file (ValueError for a size or `converge` render()
    refuses: the file is then left as it was)."""
    return write_png(capture(size, converge), path)
