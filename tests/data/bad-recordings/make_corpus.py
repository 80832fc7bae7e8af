#!/usr/bin/env python3
"""Regenerates the bad-recording corpus: small hand-written track files, one defect each.

Each case is (name, format, files, expected). `files` maps file names to their text (bytes
for the binary case); the first is the one given to `gdch extract`. `expected` is the message
gdch must print after "gdch extract: ", with FILE standing for that file's path (or META for
the inD tracks meta file), written by hand from docs/data.md. Writes the cases into folders
NAME/ and expected.tsv (name TAB format TAB first file TAB expected). Run it after changing
the cases; commit its output. No row here comes from a dataset.
"""
import os, shutil

here = os.path.dirname(os.path.abspath(__file__))

I_HEAD = "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n"
I_ROW1 = "1,1,100,car,10.0,20.0,3.0,4.0,0.9273,4.8,1.9\n"
I_ROW2 = "1,2,200,car,10.3,20.4,3.0,4.0,0.9273,4.8,1.9\n"

def inter(*rows):
    return {"vehicle_tracks_000.csv": I_HEAD + I_ROW1 + "".join(rows)}

def row2(**change):
    """The second INTERACTION row with some fields replaced."""
    cols = I_HEAD.strip().split(",")
    vals = I_ROW2.strip().split(",")
    for k, v in change.items():
        vals[cols.index(k)] = v
    return ",".join(vals) + "\n"

D_REC = ("recordingId,locationId,frameRate\n3,4,25\n")
D_META_HEAD = "recordingId,trackId,width,length,class\n"
D_META = D_META_HEAD + "3,1,1.8,4.5,car\n"
D_HEAD = "recordingId,trackId,frame,xCenter,yCenter,heading,xVelocity,yVelocity,lonAcceleration\n"
D_ROW1 = "3,1,0,10.0,-20.0,90.0,0.0,5.0,0.5\n"

def ind(tracks_rows, meta=D_META, rec=D_REC):
    return {"03_tracks.csv": D_HEAD + tracks_rows, "03_tracksMeta.csv": meta,
            "03_recordingMeta.csv": rec}

N_HEAD = "Vehicle_ID,Frame_ID,Global_Time,Local_X,Local_Y,v_Length,v_Width,v_Class,v_Vel,v_Acc\n"
N_ROW1 = "7,10,1118847869000,10.0,100.0,15.0,6.0,2,30.0,1.0\n"

def ngsim(*rows, head=N_HEAD):
    return {"trajectories-0830am.csv": head + N_ROW1 + "".join(rows)}

CASES = [
    # INTERACTION
    ("i-header-only", "interaction", {"vehicle_tracks_000.csv": I_HEAD},
     "FILE: no rows after the header (an empty recording)"),
    ("i-length-text-later-row", "interaction", inter(row2(length="abc")),
     "FILE: line 3, column 10 (length): expected a number, found 'abc'"),
    ("i-length-negative-later-row", "interaction", inter(row2(length="-4.8")),
     "FILE: line 3, column 10 (length): expected a vehicle length in [0.5, 30] m, found -4.8"),
    ("i-width-too-wide", "interaction", inter(row2(width="9")),
     "FILE: line 3, column 11 (width): expected a vehicle width in [0.3, 5] m, found 9"),
    ("i-frame-fractional", "interaction", inter(row2(frame_id="2.5")),
     "FILE: line 3, column 2 (frame_id): expected an integer, found '2.5'"),
    ("i-frame-negative", "interaction", inter(row2(frame_id="-2")),
     "FILE: line 3, column 2 (frame_id): expected a frame number >= 0, found -2"),
    ("i-frame-off-grid", "interaction", inter(row2(frame_id="5")),
     "FILE: line 3, column 2 (frame_id): frame 5 at 200 ms is off the file's grid of one frame "
     "per 100 ms (its first row puts frame 0 at 0 ms)"),
    ("i-frame-renamed", "interaction",
     {"vehicle_tracks_000.csv": I_HEAD.replace("frame_id", "frame") + I_ROW1},
     "FILE: line 1: missing column 'frame_id' (the header has: track_id, frame, timestamp_ms, "
     "agent_type, x, y, vx, vy, psi_rad, length, width)"),
    ("i-time-fractional", "interaction", inter(row2(timestamp_ms="200.5")),
     "FILE: line 3, column 3 (timestamp_ms): expected an integer, found '200.5'"),
    ("i-time-negative", "interaction", inter(row2(frame_id="0", timestamp_ms="-100")),
     "FILE: line 3, column 3 (timestamp_ms): expected a time >= 0 ms, found -100"),
    ("i-velocity-too-fast", "interaction", inter(row2(vx="80")),
     "FILE: line 3, column 7 (vx): expected a velocity component in [-70, 70] m/s, found 80"),
    ("i-speed-too-fast", "interaction", inter(row2(vx="60", vy="60")),
     "FILE: line 3, column 7 (vx): expected a speed in [0, 70] m/s, found 84.8528 m/s"),
    ("i-position-far", "interaction", inter(row2(x="2000000")),
     "FILE: line 3, column 5 (x): expected a position within 1000 km of the origin in [-1e+06, "
     "1e+06] m, found 2000000"),
    ("i-heading-beyond-a-turn", "interaction", inter(row2(psi_rad="10")),
     "FILE: line 3, column 9 (psi_rad): expected a heading within one turn of 0 ([-6.28319, "
     "6.28319]), found 10"),
    ("i-class-changes", "interaction", inter(row2(agent_type="truck")),
     "FILE: line 3, column 4 (agent_type): track 1 was 'car' on an earlier row, found truck"),
    ("i-y-nan", "interaction", inter(row2(y="nan")),
     "FILE: line 3, column 6 (y): expected a finite number, found 'nan'"),
    ("i-x-empty", "interaction", inter(row2(x="")),
     "FILE: line 3, column 5 (x): expected a number, found an empty field"),
    ("i-same-time-twice", "interaction", inter(I_ROW1),
     "FILE: track 1: two samples at the same time 0.100000 s"),
    ("i-random-bytes", "interaction",
     {"vehicle_tracks_000.csv": bytes([0x7f, 0x45, 0x4c, 0x46, 0x02, 0x01, 0x1b, 0x5b, 0x32,
                                       0x4a, 0xff, 0xfe, 0x2c, 0x41, 0x0a, 0x00, 0x01])},
     "FILE: line 1: missing column 'track_id' (the header has: \\x7fELF\\x02\\x01\\x1b[2J"
     "\\xff\\xfe, A)"),
    # inD (levelX)
    ("d-header-only", "ind", ind(""),
     "FILE: no rows after the header (an empty recording)"),
    ("d-length-too-long", "ind", ind(D_ROW1, meta=D_META_HEAD + "3,1,1.8,45,car\n"),
     "META: line 2, column 4 (length): expected a vehicle length in [0.5, 30] m, found 45"),
    ("d-width-too-narrow", "ind", ind(D_ROW1, meta=D_META_HEAD + "3,1,0.1,4.5,car\n"),
     "META: line 2, column 3 (width): expected a vehicle width in [0.3, 5] m, found 0.1"),
    ("d-heading-beyond-a-turn", "ind", ind("3,1,0,10.0,-20.0,400,0.0,5.0,0.5\n"),
     "FILE: line 2, column 6 (heading): expected a heading within one turn of 0 ([-360, 360]), "
     "found 400"),
    ("d-velocity-too-fast", "ind", ind("3,1,0,10.0,-20.0,90,100,5.0,0.5\n"),
     "FILE: line 2, column 7 (xVelocity): expected a velocity component in [-70, 70] m/s, found "
     "100"),
    ("d-frame-negative", "ind", ind("3,1,-1,10.0,-20.0,90,0.0,5.0,0.5\n"),
     "FILE: line 2, column 3 (frame): expected a frame number >= 0, found -1"),
    ("d-x-infinite", "ind", ind("3,1,0,inf,-20.0,90,0.0,5.0,0.5\n"),
     "FILE: line 2, column 4 (xCenter): expected a finite number, found 'inf'"),
    ("d-track-not-in-meta", "ind", ind(D_ROW1 + "3,2,0,12.0,-20.0,90,0.0,5.0,0.5\n"),
     "FILE: line 3, column 2 (trackId): track 2 is not in META"),
    # NGSIM
    ("n-header-only", "ngsim", {"trajectories-0830am.csv": N_HEAD},
     "FILE: no rows after the header (an empty recording)"),
    ("n-speed-negative", "ngsim", ngsim("7,11,1118847869100,10.0,103.0,15.0,6.0,2,-3,1.0\n"),
     "FILE: line 3, column 9 (v_Vel): expected a speed in [0, 70] m/s, found -3 (-0.9144 m/s)"),
    ("n-length-too-long", "ngsim", ngsim("7,11,1118847869100,10.0,103.0,200,6.0,2,30,1.0\n"),
     "FILE: line 3, column 6 (v_Length): expected a vehicle length in [0.5, 30] m, found 200 "
     "(60.96 m)"),
    ("n-frame-off-grid", "ngsim", ngsim("7,12,1118847869100,10.0,103.0,15.0,6.0,2,30,1.0\n"),
     "FILE: line 3, column 2 (Frame_ID): frame 12 at 1.11885e+12 ms is off the file's grid of "
     "one frame per 100 ms (its first row puts frame 0 at 1.11885e+12 ms)"),
    ("n-frame-missing", "ngsim", {"trajectories-0830am.csv": N_HEAD.replace("Frame_ID,", "")
                                  + "7,1118847869000,10.0,100.0,15.0,6.0,2,30.0,1.0\n"},
     "FILE: line 1: missing column 'Frame_ID' (the header has: Vehicle_ID, Global_Time, "
     "Local_X, Local_Y, v_Length, v_Width, v_Class, v_Vel, v_Acc)"),
    ("n-class-unknown", "ngsim", ngsim("7,11,1118847869100,10.0,103.0,15.0,6.0,9,30,1.0\n"),
     "FILE: line 3, column 8 (v_Class): expected v_Class 1 (motorcycle), 2 (auto) or 3 "
     "(truck), found 9"),
]

C_HEAD = ('<?xml version="1.0" encoding="UTF-8"?>\n'
          '<commonRoad commonRoadVersion="2020a" benchmarkID="ZAM_Bad-1_1_T-1" date="2026-12-24" author="gdch"'
          ' affiliation="gdch" source="hand-written" timeStepSize="0.1">\n'
          '  <lanelet id="1">\n'
          '    <leftBound><point><x>0</x><y>1.75</y></point><point><x>50</x><y>1.75</y></point></leftBound>\n'
          '    <rightBound><point><x>0</x><y>-1.75</y></point><point><x>50</x><y>-1.75</y></point></rightBound>\n'
          '    <laneletType>urban</laneletType>\n'
          '  </lanelet>\n')

def c_state(element, x, step, velocity="8", orientation="<exact>0</exact>", time=None):
    time = time if time is not None else "<exact>%d</exact>" % step
    return ("<%s><position><point><x>%s</x><y>0</y></point></position><orientation>%s</orientation>"
            "<time>%s</time><velocity><exact>%s</exact></velocity></%s>"
            % (element, x, orientation, time, velocity, element))

def commonroad(shape="<rectangle><length>4.5</length><width>1.8</width></rectangle>", initial=None,
               second=None, head=C_HEAD, kind="car"):
    """A CommonRoad 2020a file of one lanelet and one obstacle (id 7) with two states, one per
    line from line 8 on."""
    initial = initial if initial is not None else c_state("initialState", "5", 0)
    second = second if second is not None else c_state("state", "5.8", 1)
    return {"scenario.xml": head + '  <dynamicObstacle id="7">\n'
            "    <type>%s</type>\n    <shape>%s</shape>\n    %s\n    <trajectory>\n      %s\n"
            "    </trajectory>\n  </dynamicObstacle>\n</commonRoad>\n" % (kind, shape, initial, second)}

C_OBST = "/commonRoad/dynamicObstacle[@id='7']"
CASES += [
    ("c-malformed", "commonroad", {"scenario.xml": C_HEAD + "  <dynamicObstacle id=\"7\">\n    <type>car</type\n"},
     "FILE: line 9: malformed XML: Error parsing end element tag"),
    ("c-not-commonroad", "commonroad", {"scenario.xml": '<?xml version="1.0"?>\n<OpenSCENARIO>\n</OpenSCENARIO>\n'},
     "FILE: line 1: not a CommonRoad file: expected the root element <commonRoad>"),
    ("c-version-unknown", "commonroad", commonroad(head=C_HEAD.replace('"2020a"', '"2017a"')),
     "FILE: line 2: /commonRoad: commonRoadVersion \"2017a\": gdch reads 2020a and 2018b"),
    ("c-velocity-nan", "commonroad", commonroad(second=c_state("state", "5.8", 1, velocity="nan")),
     "FILE: line 13: " + C_OBST + "/trajectory/state/velocity/exact: expected a finite number, found \"nan\""),
    ("c-length-zero", "commonroad", commonroad(shape="<rectangle><length>0</length><width>1.8</width></rectangle>"),
     "FILE: line 10: " + C_OBST + "/shape/rectangle: expected a positive length and width"),
    ("c-shape-circle", "commonroad", commonroad(shape="<circle><radius>2</radius></circle>"),
     "FILE: line 10: " + C_OBST + "/shape: expected one <rectangle>; other shapes cannot be a vehicle's footprint"),
    ("c-orientation-missing", "commonroad",
     commonroad(initial=c_state("initialState", "5", 0).replace("<orientation><exact>0</exact></orientation>", "")),
     "FILE: line 11: " + C_OBST + "/initialState: missing <orientation>"),
    ("c-time-interval", "commonroad",
     commonroad(second=c_state("state", "5.8", 1, time="<intervalStart>1</intervalStart><intervalEnd>2</intervalEnd>")),
     "FILE: line 13: " + C_OBST + "/trajectory/state/time: an interval; gdch reads exact values only"),
    ("c-time-twice", "commonroad", commonroad(second=c_state("state", "5.8", 0)),
     "FILE: line 13: " + C_OBST + "/trajectory/state: a second state at time step 0"),
]

def main():
    for entry in os.listdir(here):
        path = os.path.join(here, entry)
        if os.path.isdir(path):
            shutil.rmtree(path)
    lines = []
    for name, fmt, files, expected in CASES:
        folder = os.path.join(here, name)
        os.makedirs(folder)
        for fname, text in files.items():
            data = text if isinstance(text, bytes) else text.encode()
            with open(os.path.join(folder, fname), "wb") as f:
                f.write(data)
        first = next(iter(files))
        lines.append("\t".join([name, fmt, name + "/" + first, expected]))
    with open(os.path.join(here, "expected.tsv"), "w") as f:
        f.write("\n".join(lines) + "\n")

main()
