#!/usr/bin/env python3
"""Reads a ParaView collection (.pvd, parsed as XML) and every .vtp it lists
with VTK's own reader (vtkXMLPolyDataReader), and prints what the C++ tests
check, one fact a line:

  frames N
  frame K time T file F points P cells C time_value V
  array K point|cell|field NAME COMPONENTS
  strings K NAME v1|v2|...        (string arrays of the field data)
  position K ID x y z             (the point whose `id` is ID, with --id ID)

Exit 3 when VTK cannot be imported (the tests skip then), 1 when VTK
reports an error reading a file.
usage: read_vtk.py FILE.pvd [--id ID]
"""
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    print("no-vtk")
    sys.exit(3)


def main():
    pvd = sys.argv[1]
    want_id = int(sys.argv[sys.argv.index("--id") + 1]) if "--id" in sys.argv else None
    root = ET.parse(pvd).getroot()
    if root.get("type") != "Collection":
        print("error: not a collection")
        return 1
    datasets = root.find("Collection").findall("DataSet")
    print("frames", len(datasets))
    errors = []
    for k, ds in enumerate(datasets):
        path = os.path.join(os.path.dirname(pvd), ds.get("file"))
        reader = vtkXMLPolyDataReader()
        reader.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append(path))
        reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda obj, ev: errors.append(path))
        reader.SetFileName(path)
        reader.Update()
        if errors:
            print("error: VTK could not read", path)
            return 1
        data = reader.GetOutput()
        field = data.GetFieldData()
        tv = field.GetArray("TimeValue")
        print("frame", k, "time", repr(float(ds.get("timestep"))), "file", ds.get("file"), "points",
              data.GetNumberOfPoints(), "cells", data.GetNumberOfCells(), "time_value",
              repr(tv.GetValue(0)) if tv is not None else "none")
        for where, arrays in (("point", data.GetPointData()), ("cell", data.GetCellData())):
            for a in range(arrays.GetNumberOfArrays()):
                arr = arrays.GetArray(a)
                print("array", k, where, arr.GetName(), arr.GetNumberOfComponents())
        for a in range(field.GetNumberOfArrays()):
            arr = field.GetAbstractArray(a)
            print("array", k, "field", arr.GetName(), arr.GetNumberOfComponents())
            if arr.GetDataTypeAsString() == "string":
                print("strings", k, arr.GetName(), "|".join(arr.GetValue(i) for i in range(arr.GetNumberOfTuples())))
        ids = data.GetPointData().GetArray("id")
        if want_id is not None and ids is not None:
            for i in range(ids.GetNumberOfTuples()):
                if int(ids.GetValue(i)) == want_id:
                    x, y, z = data.GetPoint(i)
                    print("position", k, want_id, repr(x), repr(y), repr(z))
                    break
    return 0


if __name__ == "__main__":
    sys.exit(main())
