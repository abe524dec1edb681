#!/usr/bin/python3
"""The web page (docs/web.md) in headless Chromium, driven by chromium-driver through
python3-selenium, served by tools/web/serve.sh (cross-origin isolated: the pthreads module):
  - each scene's default frame on the canvas equals the native `rasterkit render` PNG of the
    same request, pixel for pixel;
  - one request per group of controls (tests/web/requests.bash), given as the page's URL, too;
  - moving the shadow scene's bias slider to 0 gives the native `acne` frame, and switching the
    landscape's clipping way to "none" (grazing camera) gives the native `final-unclipped`;
  - the page logs no console error; a screenshot of each scene is saved in SCRATCH.
  test_web_page.py RASTERKIT SCRATCH          (CTest: web_page)
Exit 77 (skipped) when emscripten, Chromium, chromium-driver or python3-selenium is missing."""
import base64, os, shutil, socket, struct, subprocess, sys, time, zlib

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
rk, scratch = sys.argv[1], sys.argv[2]
missing = [t for t in ('emcc', 'node', 'chromium', 'chromedriver') if not shutil.which(t)]
try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
except ImportError:
    missing.append('python3-selenium')
if missing:
    print('test_web_page: SKIPPED: not installed: ' + ', '.join(missing) + ' (tools/setup.sh web installs them)')
    sys.exit(77)


def png_rgb(path):
    """The 8-bit RGB pixels of a PNG as rasterkit writes it (stb: 8-bit, RGB, not interlaced), rows top first."""
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', path
    at, idat, w = 8, b'', 0
    while at < len(data):
        n, kind = struct.unpack('>I4s', data[at:at + 8])
        body = data[at + 8:at + 8 + n]
        if kind == b'IHDR':
            w, h, depth, color = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and color == 2, path
        elif kind == b'IDAT':
            idat += body
        at += 12 + n
    raw, stride, out, prev = zlib.decompress(idat), w * 3, bytearray(), bytearray(w * 3)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 3] if i >= 3 else 0
            b, c = prev[i], prev[i - 3] if i >= 3 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return w, h, bytes(out)


def native(name, scene, frame, size, time_s='0', parameters='', camera=''):
    path = os.path.join(scratch, 'native_' + name + '.png')
    cmd = [rk, 'render', '--scene', scene, '--frame', frame, '--size', size, '--time', time_s, '--out', path]
    if camera:
        cmd += ['--camera', camera]
    for item in filter(None, parameters.split(',')):
        cmd += ['--set', item]
    subprocess.run(cmd, check=True)
    return png_rgb(path)


failures = []
def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what, flush=True)
    if not ok:
        failures.append(what)


shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
start = time.time()
build = subprocess.run([os.path.join(root, 'tools/web/build.sh'), os.path.join(scratch, 'site')],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if build.returncode != 0:
    print(build.stdout[-3000:])
    print('FAIL: tools/web/build.sh')
    sys.exit(1)
print(f'test_web_page: page build {time.time() - start:.0f} s', flush=True)

with socket.socket() as s:
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
server = subprocess.Popen([os.path.join(root, 'tools/web/serve.sh'), os.path.join(scratch, 'site'), str(port)],
                          stdout=subprocess.PIPE, text=True)
server.stdout.readline()  # "serve.sh: http://..." once it listens
base = f'http://127.0.0.1:{port}/'

options = webdriver.ChromeOptions()
options.binary_location = '/usr/bin/chromium'
for a in ('--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--window-size=1400,1000'):
    options.add_argument(a)
options.set_capability('goog:loggingPrefs', {'browser': 'ALL'})
driver = webdriver.Chrome(service=Service('/usr/bin/chromedriver'), options=options)
driver.set_script_timeout(600)


def wait_frames(count, timeout=600):
    end = time.time() + timeout
    while time.time() < end:
        state = driver.execute_script('return [window.rkPage && rkPage.frames, window.rkPage && rkPage.lastError]')
        if state[1]:
            return state[1]
        if state[0] is not None and state[0] >= count:
            return ''
        time.sleep(0.05)
    return 'timed out'


def canvas_rgb():
    data = driver.execute_script("""
        const c = document.getElementById('frame');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let s = '';
        for (let i = 0; i < d.length; i += 4) s += String.fromCharCode(d[i], d[i + 1], d[i + 2]);
        return [c.width, c.height, btoa(s)];""")
    return data[0], data[1], base64.b64decode(data[2])


def same(a, b):
    if a[:2] != b[:2]:
        return f'size {a[0]}x{a[1]} against {b[0]}x{b[1]}'
    diff = sum(1 for i in range(0, len(a[2]), 3) if a[2][i:i + 3] != b[2][i:i + 3])
    return '' if diff == 0 else f'{diff} pixels differ'


def open_page(query, name):
    t = time.time()
    driver.get(base + '?' + query)
    err = wait_frames(1)
    check(not err, f'{name}: page renders ({err or "ok"})')
    return time.time() - t


size = '512x512'
timings = []
for scene in ('shadow', 'fireplace', 'landscape', 'raster-stages', 'basic'):
    wall = open_page(f'scene={scene}&size={size}', scene)
    frame = driver.execute_script("return document.getElementById('frameName').value")
    r = same(canvas_rgb(), native(scene, scene, frame, size))
    check(not r, f'{scene} {frame} {size}: canvas equals rasterkit render ({r or "identical"})')
    timings.append((scene, driver.execute_script('return [rkPage.firstFrameMs, rkPage.lastFrameMs, rkPage.threads]'), wall))
    driver.save_screenshot(os.path.join(scratch, f'screenshot_{scene}.png'))

# One request per group of controls, as URLs (set=...), against rasterkit render --set.
requests = subprocess.run(['bash', '-c', f'source {here}/requests.bash; frame_requests "$1" 256x256 | grep -v " 0$"',
                           '_', rk], stdout=subprocess.PIPE, text=True, check=True).stdout.split('\n')
for line in filter(None, requests):
    name, scene, frame, sz, t, parameters = line.split()
    open_page(f'scene={scene}&frame={frame}&size={sz}&time={t}&set={parameters}', name)
    r = same(canvas_rgb(), native(name, scene, frame, sz, t, parameters))
    check(not r, f'{name} ({parameters}): canvas equals rasterkit render --set ({r or "identical"})')


def move(parameter, value):
    """Moves a control as a user would (its value, then an input event) and waits for the frame."""
    frames = driver.execute_script('return rkPage.frames')
    driver.execute_script("""const i = document.getElementById('param-' + arguments[0]);
        i.value = arguments[1]; i.dispatchEvent(new Event('input'));""", parameter, str(value))
    err = wait_frames(frames + 1)
    check(not err, f'moving {parameter} to {value} renders ({err or "ok"})')


open_page(f'scene=shadow&frame=bias&size={size}', 'shadow bias')
move('bias.constant', 0)
r = same(canvas_rgb(), native('acne', 'shadow', 'acne', size))
check(not r, f'shadow bias with the bias slider at 0 equals the native acne frame ({r or "identical"})')

open_page(f'scene=landscape&frame=final&size={size}&camera=grazing', 'landscape final, grazing')
move('clip', 0)
r = same(canvas_rgb(), native('final-unclipped', 'landscape', 'final-unclipped', size))
check(not r, f'landscape final with clipping "none" equals the native final-unclipped frame ({r or "identical"})')

errors = [e for e in driver.get_log('browser') if e['level'] == 'SEVERE']
check(not errors, 'no console error' + ''.join('\n  ' + e['message'] for e in errors))
driver.quit()
server.terminate()
for scene, (first_ms, frame_ms, threads), wall in timings:
    print(f'test_web_page: {scene}: first frame {first_ms:.0f} ms after opening, then {frame_ms:.1f} ms a frame '
          f'({threads} threads), {wall:.1f} s to load')
print(f'test_web_page: {len(failures)} failures; screenshots in {scratch}')
sys.exit(1 if failures else 0)
