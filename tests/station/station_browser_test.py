#!/usr/bin/env python3
"""Drives `shipsim station`'s page in headless Chromium (python3-selenium, Debian's chromium-driver) and checks it
against what the simulator publishes (dds-echo's JSON lines, TMP/echo.jsonl). Run by station_browser_test.sh,
which starts the simulator, the witness and two stations (127.0.0.1:8080; 0.0.0.0:8081 with a token)."""
import argparse, json, math, os, signal, socket, subprocess, sys, time, urllib.error, urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.support.ui import Select

ap = argparse.ArgumentParser()
ap.add_argument("--tmp", required=True)
ap.add_argument("--artefacts", required=True)
ap.add_argument("--token", required=True)
ap.add_argument("--station-pid", type=int, required=True)
ap.add_argument("--bin", required=True)             # shipsim, for the ship-id clash at the end
ap.add_argument("--ship2-scenario", required=True)
ap.add_argument("--panel-scenario", required=True)  # the CI-size live panel coupling, for the worker's flags
a = ap.parse_args()
BASE, REMOTE = "http://127.0.0.1:8080/", "http://127.0.0.1:8081/"


T0 = time.time()


def step(msg):
    print(f"--- [{time.time() - T0:5.1f} s] {msg}", flush=True)


def wait_for(what, fn, timeout=15.0, every=0.1):
    t0 = time.time()
    while True:
        try:
            v = fn()
        except Exception:  # the page may not have drawn yet
            v = None
        if v:
            return v
        if time.time() - t0 > timeout:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(every)


_seen = {"offset": 0, "by_topic": {}, "last": {}}


def witness(topic):
    """Every sample of `topic` dds-echo has printed so far (read on from where the last call stopped: the file
    grows by some 400 lines a second)."""
    with open(os.path.join(a.tmp, "echo.jsonl"), "rb") as f:
        f.seek(_seen["offset"])
        chunk = f.read()
    end = chunk.rfind(b"\n") + 1  # whole lines only: the last may be being written
    for line in chunk[:end].splitlines():
        j = json.loads(line)
        _seen["by_topic"].setdefault(j["topic"], []).append(j["data"])
        _seen["last"][(j["topic"], j["data"]["ship_id"])] = j["data"]
    _seen["offset"] += end
    return _seen["by_topic"].get(topic, [])


def states_by_tick(ship_id="ship1"):
    return {s["tick"]: s for s in witness("ship_state") if s["ship_id"] == ship_id}


def last_state(ship_id="ship1"):
    witness("ship_state")
    return _seen["last"][("ship_state", ship_id)]


def statuses(ship_id="ship1"):
    return [s for s in witness("sim_status") if s["ship_id"] == ship_id]


def wgs84_offset(lat0, lon0, lat, lon):
    """North and east metres of (lat, lon) from (lat0, lon0) on the tangent plane at lat0 (WGS-84 radii)."""
    a, e2 = 6378137.0, 6.69437999014e-3
    s = math.sin(math.radians(lat0))
    w = math.sqrt(1 - e2 * s * s)
    return (math.radians(lat - lat0) * a * (1 - e2) / w**3,
            math.radians(lon - lon0) * a / w * math.cos(math.radians(lat0)))


def browser():
    o = webdriver.ChromeOptions()
    for arg in ["--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,1000",
                "--disable-background-networking", "--disable-component-update", "--no-first-run",
                f"--user-data-dir={a.tmp}/chromium-{time.time_ns()}"]:
        o.add_argument(arg)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver", log_path=os.path.join(a.tmp, "chromedriver.log")),
                            options=o)


def http_status(url, headers=None):
    try:
        with urllib.request.urlopen(urllib.request.Request(url, headers=headers or {}), timeout=5) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode()


def ws_handshake(port, path, origin=None):
    """The HTTP status of a WebSocket upgrade request (a raw one: no client library needed)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=5)
    req = (f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
           "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n")
    if origin:
        req += f"Origin: {origin}\r\n"
    s.sendall((req + "\r\n").encode())
    status = int(s.recv(4096).split(b"\r\n")[0].split(b" ")[1])
    s.close()
    return status


def field(name):
    """A value of ship1's conning panel (redrawn on every ShipState: read in one script)."""
    return d.execute_script(f"return document.querySelector('#card-ship1 [data-field={name}]').textContent")


def set_view(**v):
    """The chart's view through the page's own pan/zoom state (follow, x_m, y_m, scale)."""
    d.execute_script("window.station.setView(arguments[0])", v)


def fill(id_, text):
    e = d.find_element(By.ID, id_)
    e.clear()
    e.send_keys(text)


d = browser()
try:
    # ---- the page loads from the station alone, and draws the ship ------------------------------------------------
    step("page loads and connects")
    d.get(BASE)
    drawn = wait_for("the ship drawn", lambda: d.execute_script("return window.station.drawn().ship1"), 20)
    link = wait_for("the link line", lambda: "simulator on DDS domain 0" in d.find_element(By.ID, "link").text and
                    d.find_element(By.ID, "link").text)
    print("link:", link)
    # both ships of the exercise; the instructor works on ship1
    wait_for("both ships on the page", lambda: d.execute_script(
        "const d = window.station.drawn(); return d.ship1 && d.ship2 && document.getElementById('card-ship2')"))
    Select(d.find_element(By.ID, "ship-select")).select_by_value("ship1")
    assert d.find_element(By.ID, "controls-ship").text == "ship1"
    urls = d.execute_script("return performance.getEntriesByType('resource').map(e => e.name)")
    assert all(u.startswith(BASE) or u.startswith("ws://127.0.0.1:8080/") for u in urls), urls
    for path in ["/", "/station.js", "/station.css"]:
        code, _ = http_status(BASE.rstrip("/") + path)
        assert code == 200, (path, code)
    assert http_status(BASE + "nothing.html")[0] == 404

    # ---- the drawn position follows ShipState ---------------------------------------------------------------------
    step("the drawn position follows ShipState")
    info = d.execute_script("return window.station.state.ships.get('ship1').info")
    assert info and info["lpp_m"] == 175.0, info
    scale = 1.5  # px per m
    set_view(follow=False, x_m=drawn["x_m"] + 40, y_m=drawn["y_m"], scale=scale)

    def snap():
        """The tick the chart drew last and the reference mark's centre on the screen, in one frame."""
        return d.execute_script("""
          const s = window.station.drawn().ship1, r = document.getElementById('ref-ship1').getBoundingClientRect();
          const g = document.getElementById('ship-ship1').getBoundingClientRect();
          return {tick: s.tick, cx: r.left + r.width / 2, cy: r.top + r.height / 2, hull_w: g.width, hull_h: g.height,
                  tick_attr: Number(document.getElementById('ship-ship1').dataset.tick)};""")

    time.sleep(0.5)
    s1 = snap()
    time.sleep(2.5)
    s2 = snap()
    by_tick = wait_for("the witness has both ticks",
                       lambda: (lambda m: m if s1["tick"] in m and s2["tick"] in m else None)(states_by_tick()))
    w1, w2 = by_tick[s1["tick"]], by_tick[s2["tick"]]
    assert s1["tick_attr"] == s1["tick"] and s2["tick"] > s1["tick"], (s1, s2)
    # screen: east to the right, north up
    want_dx, want_dy = (w2["y_m"] - w1["y_m"]) * scale, -(w2["x_m"] - w1["x_m"]) * scale
    got_dx, got_dy = s2["cx"] - s1["cx"], s2["cy"] - s1["cy"]
    print(f"ticks {s1['tick']} -> {s2['tick']}: moved ({got_dx:.1f}, {got_dy:.1f}) px, ShipState says "
          f"({want_dx:.1f}, {want_dy:.1f}) px")
    assert abs(want_dy) > 30, "the ship should have moved tens of metres"
    assert abs(got_dx - want_dx) < 1.0 and abs(got_dy - want_dy) < 1.0
    # to scale: heading north, the hull's box is Lpp by B
    assert abs(w2["heading_rad"]) < 0.01, w2["heading_rad"]
    assert abs(s2["hull_h"] - 175.0 * scale) < 2 and abs(s2["hull_w"] - info["breadth_m"] * scale) < 2, s2
    # the conning panel shows the state's numbers
    sog = field("sog")
    assert abs(float(sog.split()[0]) - w2["sog_mps"] / (1852 / 3600)) < 0.1, sog
    # free pan with the mouse, zoom with the wheel and the buttons, back to following the ship
    view = lambda: d.execute_script("return window.station.view()")
    v0 = view()
    chart = d.find_element(By.ID, "chart")
    ActionChains(d).move_to_element(chart).click_and_hold().move_by_offset(120, 60).release().perform()
    v1 = view()
    assert not v1["follow"]
    assert abs((v0["y_m"] - v1["y_m"]) * scale - 120) < 1 and abs((v1["x_m"] - v0["x_m"]) * scale - 60) < 1, (v0, v1)
    d.find_element(By.ID, "btn-zoom-in").click()
    assert abs(view()["scale"] / scale - 1.5) < 1e-9
    ActionChains(d).scroll_to_element(chart).scroll_by_amount(0, 100).perform()  # wheel down: out, x 0.8
    wait_for("the wheel's zoom", lambda: abs(view()["scale"] / scale - 1.2) < 1e-9, 5)
    d.find_element(By.ID, "btn-follow").click()
    time.sleep(0.3)
    # one script, so both are of the same frame
    v2, dr = d.execute_script("return [window.station.view(), window.station.drawn().ship1]")
    assert v2["follow"] and abs(v2["x_m"] - dr["x_m"]) < 1e-6 and abs(v2["y_m"] - dr["y_m"]) < 1e-6, (v2, dr)
    # the second ship, from its own origin, on ship1's chart
    i1 = d.execute_script("return window.station.state.ships.get('ship1').info")
    i2 = d.execute_script("return window.station.state.ships.get('ship2').info")
    dn, de = wgs84_offset(i1["origin_lat_deg"], i1["origin_lon_deg"], i2["origin_lat_deg"], i2["origin_lon_deg"])
    dr2 = d.execute_script("return window.station.drawn().ship2")
    print(f"ship2: origin {dn:.1f} m north, {de:.1f} m east of ship1's; drawn at chart x {dr2['chart_x_m']:.1f} m, "
          f"y {dr2['chart_y_m']:.1f} m from its x {dr2['x_m']:.1f} m, y {dr2['y_m']:.1f} m")
    assert 100 < dn < 120 and 100 < de < 125, (dn, de)
    assert abs(dr2["chart_x_m"] - (dr2["x_m"] + dn)) < 0.05 and abs(dr2["chart_y_m"] - (dr2["y_m"] + de)) < 0.05
    assert dr2["tick"] in states_by_tick("ship2")
    set_view(follow=True, scale=0.9)

    # ---- the instructor's orders go to the selected ship ------------------------------------------------------------
    step("an order to the other ship")
    rps1 = last_state("ship1")["rps_ordered"]
    Select(d.find_element(By.ID, "ship-select")).select_by_value("ship2")
    assert d.find_element(By.ID, "controls-ship").text == "ship2"
    fill("telegraph-rpm", "60")
    d.find_element(By.ID, "order-telegraph").click()
    wait_for("the command result",
             lambda: d.find_element(By.ID, "last-result").text == "sent to ship2: telegraph 60 rpm")
    wait_for("ship2's telegraph in its ShipState", lambda: last_state("ship2")["rps_ordered"] == 1.0)
    assert all(s["rps_ordered"] == rps1 for s in witness("ship_state") if s["ship_id"] == "ship1"), "ship1 unchanged"
    Select(d.find_element(By.ID, "ship-select")).select_by_value("ship1")
    assert d.find_element(By.ID, "controls-ship").text == "ship1"

    # ---- a sea state from the page reaches the simulator's WaveField ----------------------------------------------
    step("sea state from the page")
    fill("wave-h", "2.5"); fill("wave-t", "9"); fill("wave-dir", "30")
    d.find_element(By.ID, "apply-waves").click()
    # the previous order's result stays shown until this one's arrives: wait for a waves result
    res = wait_for("the command result", lambda: (lambda t: t if "waves" in t else None)(
        d.find_element(By.ID, "last-result").text))
    assert res.startswith("sent to ship1: waves H 2.5 m, T 9 s, from 30 deg"), res
    wf = wait_for("a WaveField of the new sea in the witness",
                  lambda: [w for w in witness("wave_field") if abs(w["height_m"] - 2.5) < 1e-9])
    w = wf[-1]
    assert w["spectrum"] == 0 and abs(w["period_s"] - 9) < 1e-9 and abs(math.degrees(w["direction_rad"]) - 30) < 1e-6, w
    wait_for("the page's wave legend", lambda: float(d.find_element(By.ID, "wave-legend").get_attribute("data-height"))
             == 2.5)
    wait_for("a wave field with waves in it on the page", lambda: d.execute_script(
        "const w = window.station.state.ships.get('ship1').waves; return w.height_m == 2.5 && w.ramp == 1 && "
        "w.elevation_m.some(z => Math.abs(z) > 0.3)"), 20)

    # ---- an irregular sea: the page's JONSWAP fields, the simulator's sea state -----------------------------------
    step("an irregular sea from the page")
    Select(d.find_element(By.ID, "wave-spectrum")).select_by_value("jonswap")
    fill("wave-gamma", "2"); fill("wave-spreading", "0"); fill("wave-seed", "7")
    d.find_element(By.ID, "apply-waves").click()
    res = wait_for("the command result", lambda: (lambda t: t if "JONSWAP" in t else None)(
        d.find_element(By.ID, "last-result").text))
    assert res.startswith("sent to ship1: waves JONSWAP Hs 2.5 m, Tp 9 s, from 30 deg, gamma 2, spreading 0"), res
    w = wait_for("a JONSWAP WaveField in the witness",
                 lambda: [w for w in witness("wave_field") if w["ship_id"] == "ship1" and w["spectrum"] == 1])[-1]
    assert (w["height_m"], w["period_s"], w["gamma"], w["seed"]) == (2.5, 9, 2, 7), w
    wait_for("the page's legend",
             lambda: "JONSWAP Hs 2.50 m Tp 9.00 s from 30°" in d.find_element(By.ID, "wave-legend").text)
    Select(d.find_element(By.ID, "wave-spectrum")).select_by_value("regular")

    # ---- pause and resume from the page --------------------------------------------------------------------------
    step("pause and resume")
    d.find_element(By.ID, "btn-pause").click()
    wait_for("ShipState paused (status_flags bit 2)", lambda: last_state()["status_flags"] & 4)
    wait_for("PAUSED on the page",
             lambda: d.execute_script("return !!document.querySelector('#card-ship1 [data-flag=paused]')"))
    t_paused = last_state()["sim_time_s"]
    time.sleep(1.0)
    assert last_state()["sim_time_s"] == t_paused, "simulated time stands still while paused"
    d.find_element(By.ID, "btn-resume").click()
    wait_for("ShipState running again", lambda: not last_state()["status_flags"] & 4 and
             last_state()["sim_time_s"] > t_paused)
    wait_for("PAUSED gone from the page", lambda: d.execute_script(
        "return !document.querySelector('#card-ship1 [data-flag=paused]')"))

    # ---- bad values: the station's parse error, the simulator's own reason -----------------------------------------
    step("bad values")
    fill("rudder-deg", "abc")
    d.find_element(By.ID, "order-rudder").click()
    wait_for("the station's refusal",
             lambda: d.find_element(By.ID, "last-result").text == "not sent: rudder: 'abc' is not a number")
    fill("wave-h", "40")
    d.find_element(By.ID, "apply-waves").click()
    li = wait_for("the simulator's rejection on the page", lambda: [r for r in d.execute_script(
        "return [...document.querySelectorAll('#rejections li')].map(e => e.dataset.reason || '')")
        if r.startswith("SET_WAVES")], 15)
    reasons = {r["reason"] for s in witness("sim_status") for r in s["recent_rejections"] if r["source"] == "dds"}
    print("rejected, as the page shows it:", li[0])
    assert li[0] in reasons and "height" in li[0], (li, reasons)
    fill("wave-h", "2.5")

    # ---- a turn: rudder from the page; the screenshot ---------------------------------------------------------------
    step("rudder order and a turn")
    fill("rudder-deg", "35")
    d.find_element(By.ID, "order-rudder").click()
    at_order = wait_for("rudder ordered in ShipState", lambda: [
        s for s in witness("ship_state")
        if s["ship_id"] == "ship1" and abs(s["rudder_ordered_rad"] - math.radians(35)) < 1e-9])[0]

    def turned():  # degrees to starboard since the order, across the 360 wrap
        dpsi = last_state()["heading_rad"] - at_order["heading_rad"]
        return math.degrees((dpsi + math.pi) % (2 * math.pi) - math.pi)
    wait_for("40 degrees of turn to starboard", lambda: turned() > 40, 120, 0.5)
    print(f"turned {turned():.1f} deg since the order")
    # the whole track and the ship in the picture
    track = d.execute_script("return window.station.state.ships.get('ship1').track")
    xs, ys = [p[1] for p in track], [p[2] for p in track]
    span = max(max(xs) - min(xs), max(ys) - min(ys), 200)
    set_view(follow=False, x_m=(max(xs) + min(xs)) / 2, y_m=(max(ys) + min(ys)) / 2 + 40, scale=min(1.2, 420 / span))
    time.sleep(0.6)
    rud = field("rudder_ordered")
    assert rud == "35.0°", rud
    shot = os.path.join(a.artefacts, "station_turn.png")
    assert d.save_screenshot(shot) and os.path.getsize(shot) > 20000, shot
    print("screenshot:", shot)

    # ---- reset from the page: the simulator starts over (time, position, the rudder order), the page's track too ----
    step("reset")
    t_before = last_state()["sim_time_s"]
    d.find_element(By.ID, "btn-reset").click()
    s0 = wait_for("ShipState from the start again",
                  lambda: (lambda s: s if s["sim_time_s"] < min(5.0, t_before / 2) else None)(last_state()))
    assert abs(s0["rudder_ordered_rad"]) < 1e-12, s0  # the initial order: amidships
    assert math.hypot(s0["x_m"], s0["y_m"]) < 5.0 * 8.0, s0  # back at the origin (under 8 m/s for at most 5 s)
    wait_for("the page's track restarted with the simulator", lambda: d.execute_script(
        "const t = window.station.state.ships.get('ship1').track; return t.length > 0 && t[0][0] < 5.0"))
    wait_for("rudder amidships on the page", lambda: field("rudder_ordered") == "0.0°")
    wait_for("5 s of simulated time since the reset", lambda: last_state()["sim_time_s"] > 5.0, 30)

    # ---- reload and close: nothing reaches the simulator, it runs on ------------------------------------------------
    step("reload and close")
    before = statuses()[-1]
    d.refresh()
    wait_for("the reloaded page draws the ship", lambda: d.execute_script("return window.station.drawn().ship1"), 20)
    npts = d.execute_script("return document.getElementById('track-ship1').points.numberOfItems")
    assert npts >= 4, f"the reloaded page got the track since the reset from the station ({npts} points)"
finally:
    d.quit()
t_closed = time.time()
after = wait_for("8 s of simulated time after the close", lambda: (lambda st: st[-1] if st[-1]["sim_time_s"] >
                 before["sim_time_s"] + 8 else None)(statuses()), 30)
for k in ["dds_commands_accepted", "dds_commands_rejected"]:
    assert after[k] == before[k], (k, before[k], after[k])
assert not after["paused"] and after["sim_time_s"] > before["sim_time_s"]
os.kill(a.station_pid, 0)  # the station is still up
print(f"after reload and close: sim time {before['sim_time_s']:.1f} -> {after['sim_time_s']:.1f} s, DDS commands "
      f"accepted {after['dds_commands_accepted']}, rejected {after['dds_commands_rejected']} (unchanged)")

# ---- beyond loopback: the token --------------------------------------------------------------------------------
step("the token of a station beyond loopback")
assert http_status(REMOTE)[0] == 401
assert http_status(REMOTE + "station.js")[0] == 401
assert http_status(REMOTE + "?token=" + "0" * 32)[0] == 401
assert http_status(REMOTE + "?token=" + a.token)[0] == 200
assert http_status(REMOTE + "station.js?token=" + a.token)[0] == 200
assert http_status(REMOTE + "station.js", {"Cookie": "shipsim_station_token=" + a.token})[0] == 200
assert http_status(REMOTE + "station.js", {"Cookie": "shipsim_station_token=" + "1" * 32})[0] == 401
assert ws_handshake(8081, "/ws") == 401
assert ws_handshake(8081, "/ws?token=" + "f" * 32) == 401
assert ws_handshake(8081, "/ws?token=" + a.token) == 101
# another site's page in the same browser may not use the station (on loopback as well)
assert ws_handshake(8080, "/ws", origin="http://other.invalid") == 403
assert ws_handshake(8080, "/ws", origin="http://127.0.0.1:8080") == 101
d = browser()
try:
    d.get(REMOTE + "?token=" + a.token)
    wait_for("the page with the token draws the ship", lambda: d.execute_script("return window.station.drawn().ship1"))
    # ---- a second simulator under ship2's id: both bridges count it, ship2's card flags it, ship1's does not ----
    step("a ship-id clash: another simulator as ship2")
    clash = subprocess.Popen([a.bin, "run", a.ship2_scenario, "--ship-id", "ship2", "--duration", "3600",
                              "--dds-state-rate", "10", "--no-status", "--telemetry",
                              os.path.join(a.tmp, "tel_clash.json")],
                             stdout=open(os.path.join(a.tmp, "clash.out"), "w"),
                             stderr=open(os.path.join(a.tmp, "clash.err"), "w"))
    try:
        wait_for("ship2's card flags the clash", lambda: d.execute_script(
            "return !!document.querySelector('#card-ship2 [data-flag=ship-id-clash]')"), 30)
        assert d.execute_script("return !document.querySelector('#card-ship1 [data-flag=ship-id-clash]')"), \
            "ship1's card flags a clash it does not have"
        text = d.execute_script("return document.querySelector('#card-ship2 [data-flag=ship-id-clash]').textContent")
        assert text == "SHIP ID CLASH (1)", text
    finally:
        clash.send_signal(signal.SIGTERM)
        assert clash.wait(20) == 0, "the clashing run's exit on SIGTERM"
    err = open(os.path.join(a.tmp, "clash.err")).read()
    assert "another simulator publishes ship id 'ship2'" in err, err
    # ---- a third ship on the live panel solver, whose answers throw from 3 s on: its card says so ----
    step("a ship whose live panel worker fails: ship3's card flags it")
    env = dict(os.environ, SHIPSIM_CACHE_DIR=os.path.join(a.tmp, "panel_cache"), OPENBLAS_NUM_THREADS="1")
    failing = subprocess.Popen([a.bin, "run", a.panel_scenario, "--ship-id", "ship3", "--deterministic", "--speed", "1",
                                "--dds-state-rate", "10", "--no-status", "--worker-fault", "throw@3"],
                               stdout=open(os.path.join(a.tmp, "failing.out"), "w"),
                               stderr=open(os.path.join(a.tmp, "failing.err"), "w"), env=env)
    try:
        for flag in ("worker-rejected", "seakeeping-table"):
            wait_for(f"ship3's card flags {flag}", lambda: d.execute_script(
                f"return !!document.querySelector('#card-ship3 [data-flag={flag}]')"), 40)
        wait_for("ship3's card counts the exceptions", lambda: d.execute_script(
            "const e = document.querySelector('#card-ship3 [data-field=worker_faults]');"
            "return !!e && / exc [1-9]/.test(e.textContent)"), 20)
        assert d.execute_script("return document.querySelector('#card-ship3 [data-field=worker_weight]')"
                                ".textContent") == "0.00"
        assert d.execute_script("return !document.querySelector('#card-ship1 [data-flag=worker-rejected]')"), \
            "ship1 (no worker) flags a worker fault"
    finally:
        failing.send_signal(signal.SIGTERM)
        assert failing.wait(20) == 0, "the failing ship's exit on SIGTERM"
finally:
    d.quit()
print("browser checks passed")
