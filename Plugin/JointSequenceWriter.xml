<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="JointSequenceWriter"
                 class="vtkJointSequenceWriter"
                 label="Joint Sequence Writer">
      <Documentation
        short_help="Write every time step as one joint table."
        long_help="Writes joint positions over time as a tab or comma separated table.">
        One row per time step, three columns per joint, in the format the Joint Sequence
        Reader reads (comma separated for .csv, tab separated otherwise). Values are written
        exactly (the shortest text that reads back to the same number). The file is
        replaced only once the whole table is written.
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
        <Documentation>The table to write (.tsv or .csv).</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="tsv csv"
                       file_description="Joint Sequence Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
