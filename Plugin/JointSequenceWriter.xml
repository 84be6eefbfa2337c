<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <!-- File > Save Data and SaveData() take the first writer, in the order of the proxies'
         names, that writes the data with the file's extension: ParaView's own CSVWriter
         also claims .csv and .tsv (one time step, the points only), so this name sorts
         before it. Scripts and menus use the label. -->
    <WriterProxy name="AJointSequenceWriter"
                 class="vtkJointSequenceWriter"
                 label="Joint Sequence Writer">
      <Documentation
        short_help="Write every time step as one joint table, or as a C3D."
        long_help="Writes joint positions over time as a tab or comma separated table, or a C3D file.">
        One row per time step, three columns per joint, in the format the Joint Sequence
        Reader reads (comma separated for .csv, tab separated otherwise). Values are written
        exactly (the shortest text that reads back to the same number). A .c3d is written over
        the C3D the recording was read from (every byte kept but the samples that changed,
        marked as processed), or new (float storage, one frame rate) for a recording read
        from another format. A .json, .xlsx or .mat is the reference toolbox's layout; a folder, or a pattern
        with one '*' (out/frame_*.json), gets one JSON frame per pose. The file is replaced
        only once it is completely written.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The temporal polydata to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The file to write (.tsv, .csv, .c3d, .json, .xlsx, .mat; a folder, or a pattern such as out/frame_*.json, for one JSON frame per pose).</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="tsv csv c3d json xlsx mat"
                       file_description="Joint Sequence Files (tables, C3D, JSON, XLSX, MAT)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
