"""RTPS datagrams on the loopback interface, for the tests and benchmarks that look at the
wire: a recorder (an AF_PACKET socket on lo; root only) and a reader of the RTPS submessages
that tells which topic each one belongs to, from the discovery traffic recorded with it."""

import socket
import struct
import threading
import time

RTPS_PORT_BASE = 7400
RTPS_DOMAIN_GAIN = 250

# Submessage ids (RTPS 2.2, 9.4.5).
ACKNACK, HEARTBEAT, GAP, INFO_TS, INFO_DST = 0x06, 0x07, 0x08, 0x09, 0x0E
NACK_FRAG, HEARTBEAT_FRAG, DATA, DATA_FRAG = 0x12, 0x13, 0x15, 0x16
KIND_NAMES = {ACKNACK: "acknack", HEARTBEAT: "heartbeat", GAP: "gap", DATA: "data",
              DATA_FRAG: "data_frag", NACK_FRAG: "nack_frag", HEARTBEAT_FRAG: "heartbeat_frag"}
# Builtin endpoints (RTPS 2.2, 9.3.1.4): entity id -> what they carry.
BUILTIN = {0x000100C2: "spdp", 0x000100C7: "spdp", 0x000003C2: "sedp_publications",
           0x000003C7: "sedp_publications", 0x000004C2: "sedp_subscriptions",
           0x000004C7: "sedp_subscriptions", 0x000200C2: "liveliness", 0x000200C7: "liveliness",
           0xFF0003C2: "secure_sedp_publications", 0xFF0003C7: "secure_sedp_publications",
           0xFF0004C2: "secure_sedp_subscriptions", 0xFF0004C7: "secure_sedp_subscriptions",
           0xFF0200C2: "secure_liveliness", 0xFF0200C7: "secure_liveliness",
           0x000201C3: "handshake", 0x000201C4: "handshake", 0xFF0202C3: "volatile_secure",
           0xFF0202C4: "volatile_secure", 0xFF0101C2: "secure_spdp", 0xFF0101C7: "secure_spdp"}
PID_TOPIC_NAME, PID_ENDPOINT_GUID, PID_SENTINEL = 0x0005, 0x005A, 0x0001


class Recorder(threading.Thread):
    """Records the UDP datagrams sent on lo to the RTPS ports of `domains` (7400 + 250 x
    domain and the 250 ports above): at most `limit`, for at most `seconds`. Each is kept as
    (wall time, destination address, port, payload)."""

    def __init__(self, domains, limit=20000, seconds=60.0):
        super().__init__(daemon=True)
        self.ports = [(RTPS_PORT_BASE + RTPS_DOMAIN_GAIN * d,
                       RTPS_PORT_BASE + RTPS_DOMAIN_GAIN * (d + 1)) for d in domains]
        self.limit = limit
        self.deadline = time.time() + seconds
        self.packets = []
        self.stopping = threading.Event()
        self.sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 8 << 20)
        self.sock.bind(("lo", 0))
        self.sock.settimeout(0.2)

    def run(self):
        while (not self.stopping.is_set() and len(self.packets) < self.limit
               and time.time() < self.deadline):
            try:
                frame, addr = self.sock.recvfrom(65535)
            except socket.timeout:
                continue
            # Loopback shows every frame twice, going out and coming in: keep one.
            if addr[2] == socket.PACKET_OUTGOING or len(frame) < 42 or frame[12:14] != b"\x08\x00":
                continue
            ihl = (frame[14] & 0x0F) * 4
            if frame[23] != 17:  # UDP only
                continue
            dst = socket.inet_ntoa(frame[30:34])
            udp = 14 + ihl
            port = struct.unpack("!H", frame[udp + 2:udp + 4])[0]
            if any(lo <= port < hi for lo, hi in self.ports):
                self.packets.append((time.time(), dst, port, frame[udp + 8:]))

    def stop(self):
        self.stopping.set()
        self.join(timeout=5)
        self.sock.close()


def submessages(payload):
    """(guid prefix, [(kind, flags, body)]) of one RTPS datagram, or None if it is not one."""
    if len(payload) < 20 or payload[:4] != b"RTPS":
        return None
    prefix = payload[8:20]
    out = []
    at = 20
    while at + 4 <= len(payload):
        kind, flags = payload[at], payload[at + 1]
        length = struct.unpack("<H" if flags & 1 else ">H", payload[at + 2:at + 4])[0]
        body = payload[at + 4:at + 4 + length] if length else payload[at + 4:]
        out.append((kind, flags, body))
        if length == 0:
            break
        at += 4 + length
    return prefix, out


def entity_ids(kind, flags, body):
    """(reader id, writer id) of a DATA, HEARTBEAT, ACKNACK or GAP submessage, else None."""
    if kind in (DATA, DATA_FRAG) and len(body) >= 12:
        return struct.unpack(">II", body[4:12])
    if kind in (HEARTBEAT, ACKNACK, GAP, HEARTBEAT_FRAG, NACK_FRAG) and len(body) >= 8:
        return struct.unpack(">II", body[0:8])
    return None


def _parameters(data):
    """The parameter list of a PL_CDR serialized payload: ({pid: value}, little endian), or
    None."""
    if len(data) < 4:
        return None
    little = data[1] in (0x01, 0x03)
    at, params = 4, {}
    while at + 4 <= len(data):
        pid, length = struct.unpack("<HH" if little else ">HH", data[at:at + 4])
        if pid == PID_SENTINEL:
            break
        params[pid & 0x3FFF] = data[at + 4:at + 4 + length]
        at += 4 + length
    return params, little


def discovered_topics(packets):
    """{(guid prefix, entity id): topic name} of every user endpoint announced in the
    recorded SEDP traffic (unsecured discovery only)."""
    topics = {}
    for _, _, _, payload in packets:
        parsed = submessages(payload)
        if not parsed:
            continue
        for kind, flags, body in parsed[1]:
            if kind != DATA or len(body) < 20:
                continue
            writer = struct.unpack(">I", body[8:12])[0]
            if writer not in (0x000003C2, 0x000004C2):
                continue
            inline_qos = struct.unpack("<H" if flags & 1 else ">H", body[2:4])[0]
            start = 4 + inline_qos
            if flags & 0x02:  # inline QoS present: skip its parameter list
                at = start
                while at + 4 <= len(body):
                    pid, length = struct.unpack("<HH" if flags & 1 else ">HH", body[at:at + 4])
                    at += 4 + length
                    if pid == PID_SENTINEL:
                        break
                start = at
            parsed_params = _parameters(body[start:])
            if not parsed_params:
                continue
            params, little = parsed_params
            guid, name = params.get(PID_ENDPOINT_GUID), params.get(PID_TOPIC_NAME)
            if not guid or not name or len(guid) < 16 or len(name) < 5:
                continue
            n = struct.unpack("<I" if little else ">I", name[:4])[0]
            topics[(bytes(guid[:12]), struct.unpack(">I", guid[12:16])[0])] = \
                name[4:4 + n].rstrip(b"\0").decode("ascii", "replace")
    return topics


def domain_of(port):
    return (port - RTPS_PORT_BASE) // RTPS_DOMAIN_GAIN


def census(packets):
    """Counts the recorded datagrams by (domain, what, submessage kind of the first one in
    it), where `what` is the topic of the user endpoint or the builtin endpoint's name: returns
    {(domain, what, kind): [datagrams, bytes, submessages]}."""
    topics = discovered_topics(packets)
    rows = {}
    for _, _, port, payload in packets:
        parsed = submessages(payload)
        if not parsed:
            continue
        prefix, subs = parsed
        first = None
        counted = set()
        for kind, flags, body in subs:
            ids = entity_ids(kind, flags, body)
            if ids is None:
                continue
            reader, writer = ids
            own = reader if kind in (ACKNACK, NACK_FRAG) else writer  # the sender's endpoint
            what = BUILTIN.get(own) or topics.get((bytes(prefix), own), "user %08x" % own)
            key = (domain_of(port), what, KIND_NAMES.get(kind, hex(kind)))
            row = rows.setdefault(key, [0, 0, 0])
            row[2] += 1
            if first is None:
                first = key
        if first is not None:
            rows[first][0] += 1
            rows[first][1] += len(payload)
    return rows
