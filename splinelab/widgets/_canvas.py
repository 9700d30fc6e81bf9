"""Where an explorer's frames are drawn: a canvas that owns blitting, and ipympl's specifics.

The flow runs one way. An input (a slider, the mouse) gives the explorer a newer state to
show and the explorer asks its canvas for a frame (:meth:`FrameCanvas.request_frame`).
When the frame is due the canvas runs its frame hooks (:meth:`FrameCanvas.on_frame`: the
explorer brings its artists up to the newest state there), draws, hands the frame to the
viewer and then runs its shown hooks (:meth:`FrameCanvas.on_shown`: the readouts follow
the figure, never lead it):

* the artists declared *moving* (:meth:`FrameCanvas.set_moving`) are animated: a change
  to them does not mark the figure stale;
* so when only they changed, the frame is the kept background (the figure without them)
  plus them (a blit); when anything else changed (limits, a title, the size), the
  background is rendered again first (a full draw).

On Agg a frame is due at once. Under ipympl the frame is pushed: drawn and sent to the
browser in the handler of the input itself, not when the browser asks back for it (one
round trip through the server instead of two). One frame is in flight at a time: with
each frame the canvas sends ipympl's "draw" event, which the browser answers (with a
"draw" request) once it has the image; input that arrives before that answer only updates
the state the next frame draws (latest wins), and that frame is pushed with the answer.
An answer that never comes (no view, a lost message) holds nothing up for long: after
:data:`STALE_FRAME_SECONDS` the next input, or a timer if none comes, pushes the frame.
Until a browser's canvas has said it is there ("initialized"; ipympl stops keeping the
saved image then) nothing is drawn: a notebook run without a browser (nbval) draws no
frames, and none overtakes the browser's first resize.

The image sent is the part of the figure that changed: ipympl's diff image (the changed
pixels, zero elsewhere) cut to the rectangle from the top left corner to the last changed
row and column (ipympl's browser side draws every image at the top left corner), encoded
by :func:`encode_png` (no PNG filter, zlib level 1, runs only: a few times faster than
PIL's encoder and smaller for these mostly empty images).

ipympl's canvas class, its figure manager, the PNG encoding it sends, the saved image of
a displayed canvas and the resize protocol are all here, and nowhere else.
"""

from __future__ import annotations

import asyncio
import itertools
import struct
import time
import zlib

import matplotlib as mpl
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg

__all__ = [
    "FrameCanvas",
    "AggCanvas",
    "make_canvas",
    "ipympl_active",
    "encode_png",
    "PNG_COMPRESSION",
]

#: zlib level of the PNG frames sent to the browser: diff images are mostly empty, and
#: level 1 encodes them several times faster than the default 6 for a few % more bytes.
PNG_COMPRESSION = 1
#: A frame sent longer ago than this without the browser's answer is assumed lost (the
#: view was closed, a message went astray): the next frame is sent anyway, so a figure
#: can never freeze.
STALE_FRAME_SECONDS = 0.5

_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _png_chunk(tag: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))


def encode_png(pixels: np.ndarray, level: int = PNG_COMPRESSION) -> bytes:
    """An RGBA image as PNG bytes: no filter, zlib at ``level`` with runs only.

    Parameters
    ----------
    pixels : ndarray of uint8, shape ``(h, w, 4)``, or of uint32, shape ``(h, w)``
        The image, row 0 at the top (an Agg buffer, or a view of it as 32-bit pixels).
    level : int
        zlib's compression level, 0 … 9.

    Notes
    -----
    The figures' images are mostly runs: of one colour (the white of a figure) and of
    zeros (the unchanged pixels of a diff image); zlib's run-length strategy finds those
    and nothing else, several times faster than a full search with PNG's filters.
    """
    pixels = np.asarray(pixels)
    if pixels.dtype == np.uint32 and pixels.ndim == 2:
        pixels = pixels.view(np.uint8).reshape((*pixels.shape, 4))
    if pixels.dtype != np.uint8 or pixels.ndim != 3 or pixels.shape[2] != 4:
        raise ValueError(
            f"pixels must be RGBA, uint8 of shape (h, w, 4) or uint32 of shape (h, w), "
            f"got {pixels.dtype} of shape {pixels.shape}"
        )
    height, width = pixels.shape[:2]
    if height == 0 or width == 0:
        raise ValueError(f"a PNG needs at least one pixel, got shape {pixels.shape}")
    rows = np.zeros((height, 1 + 4 * width), dtype=np.uint8)  # each row: filter 0, pixels
    rows[:, 1:] = pixels.reshape(height, 4 * width)
    compressor = zlib.compressobj(level, zlib.DEFLATED, 15, 9, zlib.Z_RLE)
    data = compressor.compress(rows) + compressor.flush()
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8 bits, RGBA
    return (
        _PNG_SIGNATURE
        + _png_chunk(b"IHDR", header)
        + _png_chunk(b"IDAT", data)
        + _png_chunk(b"IEND", b"")
    )


def diff_region(buffer: np.ndarray, last: np.ndarray) -> np.ndarray | None:
    """ipympl's diff image of ``buffer`` against ``last`` (32-bit RGBA pixels, same shape),
    cut to the rectangle from the top left corner to the last changed row and column.

    The changed pixels keep their value, the others are 0 (transparent: drawn over the
    image the browser has, they leave it as it is); nothing changed, one transparent
    pixel. None if a changed pixel is not opaque: a diff image cannot show it.
    """
    changed = buffer != last
    rows = np.flatnonzero(changed.any(axis=1))
    if rows.size == 0:
        return np.zeros((1, 1), dtype=buffer.dtype)
    height = int(rows[-1]) + 1
    width = int(np.flatnonzero(changed[:height].any(axis=0))[-1]) + 1
    region, mask = buffer[:height, :width], changed[:height, :width]
    alpha = region.view(np.uint8).reshape((height, width, 4))[:, :, 3]
    if (alpha[mask] != 255).any():
        return None
    output = np.zeros((height, width), dtype=buffer.dtype)
    np.copyto(output, region, where=mask)
    return output


_figure_numbers = itertools.count(1)
_ipympl_canvas = None


def ipympl_active() -> bool:
    """Whether ``%matplotlib widget`` (ipympl) is the backend."""
    backend = mpl.get_backend().lower()
    return "ipympl" in backend or backend in {"widget", "nbagg.ipympl"}


class FrameCanvas:
    """What an explorer's canvas adds to matplotlib's: frames, moving artists, blitting.

    A mixin for Agg-based canvases (:class:`AggCanvas`, and ipympl's, see
    :func:`make_canvas`). Counters for tests and benchmarks: ``full_draws``, ``blits``,
    ``frame_requests`` and ``frames_coalesced``.
    """

    def _init_frames(self) -> None:
        self.moving: tuple = ()
        self._frame_hooks: list = []
        self._shown_hooks: list = []
        self._background = None
        self._background_size = None
        self.frame_pending = False
        self._pending_since = 0.0
        self.full_draws = 0
        self.blits = 0
        self.frame_requests = 0
        self.frames_coalesced = 0
        self.frames_sent = 0

    # ---------------------------------------------------------------- declarations
    def set_moving(self, artists) -> None:
        """Declare the artists that updates move; they are drawn over the background."""
        for artist in self.moving:
            artist.set_animated(False)
        order = {id(ax): i for i, ax in enumerate(self.figure.axes)}
        self.moving = tuple(
            sorted(
                dict.fromkeys(artists),
                key=lambda a: (order.get(id(a.axes), len(order)), a.get_zorder()),
            )
        )
        for artist in self.moving:
            artist.set_animated(True)
        self.invalidate()

    def on_frame(self, hook) -> None:
        """Run ``hook()`` before each frame is drawn (it may move artists, not draw)."""
        self._frame_hooks.append(hook)

    def on_shown(self, hook) -> None:
        """Run ``hook()`` after each frame was handed to the viewer (e.g. the readouts of
        the state it shows)."""
        self._shown_hooks.append(hook)

    def invalidate(self) -> None:
        """Drop the kept background: the next frame is drawn in full."""
        self._background = None

    # ---------------------------------------------------------------- frames
    def request_frame(self, *, force: bool = False) -> None:
        """Ask for a frame: drawn now on Agg; under ipympl when the browser asks for it."""
        self.frame_requests += 1
        self.render_frame()

    def render_frame(self) -> None:
        """Bring the artists up to date (the frame hooks), draw one frame, hand it to the
        viewer, then run the shown hooks."""
        for hook in tuple(self._frame_hooks):
            hook()
        figure = self.figure
        size = tuple(figure.bbox.size)
        if self._background is None or figure.stale or size != self._background_size:
            FigureCanvasAgg.draw(self)  # everything but the moving artists
            self._background = self.copy_from_bbox(figure.bbox)
            self._background_size = size
            self.full_draws += 1
        else:
            self.restore_region(self._background)
            self.blits += 1
        for artist in self.moving:
            if artist.get_visible() and artist.figure is not None:  # not removed
                figure.draw_artist(artist)
        # drawing a moving artist may touch its own parts (labels placed at draw time):
        # that is this frame, not a change the next one must draw in full
        figure.stale = False
        self._send_frame()
        self.frames_sent += 1
        for hook in tuple(self._shown_hooks):
            hook()

    def _send_frame(self) -> None:
        """Hand the rendered frame to the viewer (nothing to do on Agg)."""


class AggCanvas(FrameCanvas, FigureCanvasAgg):
    """An Agg canvas with frames, for the inline and Agg modes (scripts, tests)."""

    def __init__(self, figure):
        FigureCanvasAgg.__init__(self, figure)
        self._init_frames()

    def draw(self):
        self.render_frame()


def _ipympl_canvas_class():
    """ipympl's canvas with frames, made on first use (ipympl is imported only then)."""
    global _ipympl_canvas
    if _ipympl_canvas is None:
        from ipympl.backend_nbagg import Canvas

        class IpymplCanvas(FrameCanvas, Canvas):
            def __init__(self, figure):
                Canvas.__init__(self, figure)
                self._init_frames()
                self._frame_due = False  # input newer than the frame in flight
                self._recovery = None  # the timer that pushes a due frame if no answer comes

            # ------------------------------------------------ pushed frames, one in flight
            def request_frame(self, *, force: bool = False) -> None:
                # latest wins: while a frame is in flight, input only updates the state the
                # frame hooks will draw; the browser's answer pushes the next frame
                self.frame_requests += 1
                if self.syncing_data_url:  # no browser canvas yet (or none, as in nbval):
                    self._frame_due = True  # its refresh, once initialized, draws the newest
                    return
                if self.frame_pending and not force and not self._stale():
                    self._frame_due = True
                    self.frames_coalesced += 1
                    self._recover_later()
                    return
                self._push()

            def _stale(self) -> bool:
                return time.perf_counter() - self._pending_since >= STALE_FRAME_SECONDS

            def _push(self) -> None:
                """Draw the newest state and send it now (see _send_frame)."""
                self._frame_due = False
                self.render_frame()

            def _recover_later(self) -> None:
                """If no answer comes, push the due frame after STALE_FRAME_SECONDS."""
                if self._recovery is not None:
                    return
                try:
                    loop = asyncio.get_running_loop()
                except RuntimeError:  # no event loop (a script, a test): input recovers
                    return

                def recover():
                    self._recovery = None
                    if self._frame_due:
                        self.request_frame()

                self._recovery = loop.call_later(STALE_FRAME_SECONDS, recover)

            def handle_draw(self, event):
                # the browser has the last frame: the next one may go
                self.frame_pending = False
                if self._frame_due:
                    self._push()

            def draw_idle(self):
                # matplotlib's own requests (the toolbar's pan and zoom, a resize, the
                # browser's refresh): a frame like any other, pushed
                self.request_frame()

            def draw(self):
                # a draw asked for in so many words (canvas.draw()): the newest state, now
                self._push()

            # ------------------------------------------------ what is sent
            def _send_frame(self) -> None:
                self._png_is_old = True
                self.manager.refresh_all()  # the diff image of what changed
                self.frame_pending = True
                self._pending_since = time.perf_counter()
                # ipympl's "draw" event, right behind the image (before the readouts): the
                # browser, which has the image then, answers with a "draw" request
                # (handle_draw): the frame has arrived, the next one may go
                self.send_event("draw")

            def send_json(self, content):
                # the pointer's coordinates go to ipympl's footer, which is hidden: not sent
                # (a message on every mouse move)
                if content.get("type") == "message" and not self.footer_visible:
                    return
                Canvas.send_json(self, content)

            def get_diff_image(self):
                # matplotlib's WebAgg diff image, cut to the changed rectangle (from the top
                # left corner) and encoded by encode_png
                if not self._png_is_old:
                    return None
                buff = np.asarray(self.get_renderer().buffer_rgba()).view(np.uint32).squeeze(2)
                output = None
                if not self._force_full and buff.shape == self._last_buff.shape:
                    output = diff_region(buff, self._last_buff)  # None: not opaque
                if output is None:
                    self.set_image_mode("full")
                    output = buff
                    self._last_buff = buff.copy()
                else:
                    self.set_image_mode("diff")
                    np.copyto(self._last_buff, buff)
                self._force_full = False
                self._png_is_old = False
                return encode_png(output)

            def resize_css(self, width: float, height: float) -> None:
                """Resize to ``width`` × ``height`` CSS pixels, as the browser's handle does."""
                self.handle_resize({"width": int(width), "height": int(height)})

            def keep_image(self, png_base64: str) -> None:
                """The image a page without a kernel shows (the offline edition)."""
                ratio = getattr(self, "device_pixel_ratio", 1.0) or 1.0
                width, height = self.figure.bbox.size
                self._size = (width / ratio, height / ratio)
                self._data_url = f"data:image/png;base64,{png_base64}"

        _ipympl_canvas = IpymplCanvas
    return _ipympl_canvas


def make_canvas(figure, mode: str):
    """The canvas of an explorer's figure: ipympl's in ``"widget"`` mode, else Agg."""
    if mode != "widget":
        return AggCanvas(figure)
    from ipympl.backend_nbagg import FigureManager

    # Made by hand, not by pyplot: no global figure registry, and nothing for pyplot to
    # show a second time at the end of the cell.
    canvas = _ipympl_canvas_class()(figure)
    manager = FigureManager(canvas, next(_figure_numbers))
    canvas.footer_visible = False
    canvas.resizable = False
    # ipympl draws its toolbar over the canvas (absolutely positioned, 3 px in from the
    # edge it is put on): at the top, in the strip of the header above the figure, it
    # covers nothing of it; always shown, so that nothing fades in
    canvas.header_visible = True
    manager.set_window_title("\u00a0")  # the header strip, empty: no "Figure 3"
    canvas.toolbar_position = "top"
    canvas.toolbar_visible = "visible"
    return canvas


def resize_agg(canvas, width: float, height: float) -> None:
    """Resize an Agg canvas's figure to ``width`` × ``height`` pixels."""
    figure = canvas.figure
    figure.set_size_inches(width / figure.dpi, height / figure.dpi, forward=False)
    from matplotlib.backend_bases import ResizeEvent

    ResizeEvent("resize_event", canvas)._process()
