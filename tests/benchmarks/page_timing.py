"""What the page-side benchmarks share: change detectors armed in the page before an event
(the time from the event's stamp to the first animation frame whose canvas pixels differ),
and bringing the measured tab to the front. Used by ``bench_live.py``.
"""

#: what the page needs: change detectors on a figure, armed before the event
PAGE_SCRIPT = """
window.bench = (() => {
    const canvasOf = (root) => root.querySelector('.jupyter-matplotlib-canvas-div canvas')
        ?? root.querySelector('canvas');
    // a function returning the figure's current look, and one comparing two looks
    const watch = (root) => {
        const canvas = canvasOf(root);
        if (canvas !== null) {
            const context = canvas.getContext('2d');
            const read = () => new Uint32Array(
                context.getImageData(0, 0, canvas.width, canvas.height).data.buffer);
            const same = (a, b) => {
                if (a.length !== b.length) return false;
                for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
                return true;
            };
            return {read, same};
        }
        // interact: the output's <img>, once decoded
        const read = () => {
            const img = root.querySelector('img');
            return img !== null && img.complete && img.naturalWidth > 0 ? img.src : null;
        };
        return {read, same: (a, b) => a === b};
    };
    let armed = null;
    return {
        // start watching: the next keydown or mousemove is t0, the first frame that
        // looks different is t1
        arm(selector, events) {
            const root = document.querySelector(selector);
            const {read, same} = watch(root);
            const before = read();
            const state = armed = {t0: null, t1: null, done: false, timedOut: false};
            const start = (event) => { if (state.t0 === null) state.t0 = event.timeStamp; };
            for (const name of events)
                document.addEventListener(name, start, {capture: true, once: true});
            const began = performance.now();
            const frame = () => {
                const now = performance.now();
                if (state.t0 !== null) {
                    const look = read();
                    if (look !== null && !same(look, before)) {
                        state.t1 = now; state.done = true; return;
                    }
                }
                if (now - began > 30000) { state.done = state.timedOut = true; return; }
                requestAnimationFrame(frame);
            };
            requestAnimationFrame(frame);
        },
        result() { return armed; },
        // resolve once the figure has not changed for `quiet` ms and the kernel is idle
        // (after a first change, if `changeFirst`): the time of its last change (null if
        // none), and the first keydown since the call
        settle(selector, quiet, changeFirst = false) {
            const root = document.querySelector(selector);
            const {read, same} = watch(root);
            const idle = () => (document.querySelector('#jp-main-statusbar')?.innerText ?? '')
                .includes('Idle');
            let last = read();
            let changed = null, first = null;
            const start = (event) => { if (first === null) first = event.timeStamp; };
            document.addEventListener('keydown', start, {capture: true});
            return new Promise((resolve) => {
                const began = performance.now();
                let since = began;
                const frame = () => {
                    const now = performance.now();
                    const look = read();
                    if (look !== null && !same(look, last)) {
                        last = look; since = now; changed = now;
                    }
                    if (!idle()) since = now;
                    const waiting = changeFirst && changed === null && now - began < 30000;
                    if (!waiting && now - since >= quiet) {
                        document.removeEventListener('keydown', start, {capture: true});
                        resolve({changed, first});
                    } else requestAnimationFrame(frame);
                };
                requestAnimationFrame(frame);
            });
        },
        // a fingerprint of what the figure shows now
        pixels(selector) {
            const {read} = watch(document.querySelector(selector));
            const look = read();
            if (look === null || typeof look === 'string') return look;
            let hash = 7;
            for (let i = 0; i < look.length; i++) hash = (Math.imul(hash, 31) + look[i]) >>> 0;
            return `${look.length}:${hash}`;
        },
    };
})();
"""


def front(page) -> None:
    """Bring ``page``'s tab to the front: Chromium gives a tab behind another few frames
    (input waits for one: a mouse step behind the interact tab took about a second), so
    every subject is measured in the tab in front."""
    page.bring_to_front()
    page.wait_for_function("() => document.visibilityState === 'visible' && document.hasFocus()")
