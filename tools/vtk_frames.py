"""Reading sphdrop's VTK frames (frame_every=T) into numpy arrays, for the tools beside it.
Needs python3-vtk9 and numpy."""
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def load(path):
    """A frame's point fields by name (velocity, pressure, density, kind, id, ...) and its
    positions as "x"."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    point_data = data.GetPointData()
    fields = {point_data.GetArrayName(k): vtk_to_numpy(point_data.GetArray(k))
              for k in range(point_data.GetNumberOfArrays())}
    fields["x"] = vtk_to_numpy(data.GetPoints().GetData())
    return fields
