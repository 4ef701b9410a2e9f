#!/usr/bin/env python3
"""Parses an XML file with Python's ElementTree (a parser independent of the C++ writers) and
prints its element tree as JSON: {"tag", "attrib", "text", "children"}, tags and attribute names
without their namespace. Exits 1 with the parser's message if the file is not well-formed XML.

Used by the export tests to check the SVG and GraphML that Cicerone writes."""
import json
import sys
import xml.etree.ElementTree as ET


def local(name):
    return name.rsplit("}", 1)[-1]


def summary(element):
    return {
        "tag": local(element.tag),
        "namespace": element.tag[1:].split("}")[0] if element.tag.startswith("{") else "",
        "attrib": {local(k): v for k, v in element.attrib.items()},
        "text": "".join(element.itertext()).strip(),
        "children": [summary(child) for child in element],
    }


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: xml_summary.py FILE")
    try:
        root = ET.parse(sys.argv[1]).getroot()
    except ET.ParseError as e:
        print(f"{sys.argv[1]}: not well-formed XML: {e}", file=sys.stderr)
        sys.exit(1)
    json.dump(summary(root), sys.stdout)


if __name__ == "__main__":
    main()
