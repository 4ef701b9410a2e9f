#!/usr/bin/env python3
"""Reads an X3D file with Python's XML parser (an independent reader) and prints what it holds:
shapes=N, defs=<Transform DEF names>, labels=<U-node labels>, textures=<ImageTexture urls>.
Exits non-zero if the XML is malformed or an index points past its coordinates."""
import sys
import xml.etree.ElementTree as ET


def main(path):
    root = ET.parse(path).getroot()
    if root.tag != "X3D" or root.find("Scene") is None:
        sys.exit(f"{path}: not an X3D document (root <{root.tag}>)")
    for geometry in list(root.iter("IndexedFaceSet")) + list(root.iter("IndexedLineSet")):
        points = len(geometry.find("Coordinate").get("point").split(","))
        indices = [int(i) for i in geometry.get("coordIndex").replace(",", " ").split()]
        if max(indices) >= points:
            sys.exit(f"{path}: index {max(indices)} past {points} points")
    print(f"shapes={len(root.findall('.//Shape'))}")
    print("defs=" + ",".join(t.get("DEF", "") for t in root.iter("Transform")))
    print("labels=" + "|".join(m.get("value") for m in root.iter("MetadataString")
                               if m.get("name") == "label"))
    print("textures=" + ",".join(t.get("url") for t in root.iter("ImageTexture")))


if __name__ == "__main__":
    main(sys.argv[1])
