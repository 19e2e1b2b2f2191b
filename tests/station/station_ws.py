#!/usr/bin/env python3
"""A minimal WebSocket client of `shipsim station` (RFC 6455, text frames; no library needed), for tests that
have no browser. As a command: connect to 127.0.0.1:PORT/ws, wait for a `ship_state` of SHIP, then send each
--command (an instructor order: ACTION [ARGS...] as `shipsim instructor` takes them) and print each
command_result as a JSON line; exit 1 if something does not arrive within --timeout seconds."""
import argparse, base64, json, os, socket, struct, sys, time


class StationSocket:
    def __init__(self, port, path="/ws", timeout=10.0):
        # the station may still be starting (DDS Security's handshake, a loaded machine): retry until the timeout
        deadline = time.time() + timeout
        while True:
            try:
                self.s = socket.create_connection(("127.0.0.1", port), timeout=timeout)
                break
            except ConnectionRefusedError:
                if time.time() > deadline:
                    raise
                time.sleep(0.1)
        key = base64.b64encode(os.urandom(16)).decode()
        self.s.sendall((f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                        f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                        "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.s.recv(1)
            if not chunk:
                raise ConnectionError("closed during the handshake")
            head += chunk
        status = head.split(b"\r\n")[0]
        if b" 101 " not in status:
            raise ConnectionError(f"handshake refused: {status.decode()}")
        self.buf = b""

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.s.recv(65536)
            if not chunk:
                raise ConnectionError("closed by the station")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        """The next text message as a parsed JSON object (fragments joined; pings answered)."""
        data = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack("!H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack("!Q", self._read(8))[0]
            payload = self._read(n)  # frames from a server are not masked
            op = b0 & 0x0F
            if op == 0x9:
                self._send_frame(0xA, payload)
                continue
            if op == 0x8:
                raise ConnectionError("closed by the station")
            data += payload
            if b0 & 0x80:
                return json.loads(data.decode())

    def _send_frame(self, op, payload):
        mask = os.urandom(4)
        n = len(payload)
        head = bytes([0x80 | op]) + (bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack("!H", n))
        self.s.sendall(head + mask + bytes(p ^ mask[i % 4] for i, p in enumerate(payload)))

    def send(self, obj):
        self._send_frame(0x1, json.dumps(obj).encode())

    def close(self):
        self.s.close()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("port", type=int)
    ap.add_argument("--ship", default="ship1")
    ap.add_argument("--command", action="append", default=[], help="ACTION [ARGS...], e.g. 'waves 2 9 0'")
    ap.add_argument("--timeout", type=float, default=15)
    a = ap.parse_args()
    t0 = time.time()
    ws = StationSocket(a.port, timeout=a.timeout)
    while True:
        m = ws.recv()
        if m.get("type") == "ship_state" and m["data"]["ship_id"] == a.ship:
            print(json.dumps({"ship_state_tick": m["data"]["tick"]}), flush=True)
            break
        if time.time() - t0 > a.timeout:
            sys.exit("no ship_state in time")
    for i, c in enumerate(a.command):
        words = c.split()
        ws.send({"type": "command", "id": i + 1, "ship_id": a.ship, "action": words[0], "args": words[1:]})
        while True:
            m = ws.recv()
            if m.get("type") == "command_result" and m.get("id") == i + 1:
                print(json.dumps(m), flush=True)
                break
            if time.time() - t0 > a.timeout:
                sys.exit(f"no command_result for '{c}' in time")
    ws.close()


if __name__ == "__main__":
    main()
