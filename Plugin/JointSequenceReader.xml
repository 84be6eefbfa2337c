<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="JointSequenceReader"
                 class="vtkJointSequenceReader"
                 label="Joint Sequence Reader">
      <Documentation
        short_help="Read a motion-capture joint table."
        long_help="Reads joint positions over time from a tab or comma separated table.">
        The file has a header row "Timestamp Joint_X Joint_Y Joint_Z ..." (tab or comma
        separated), optionally preceded by "key TAB value" metadata lines (a "LengthUnit"
        line gives m, cm or mm), then one row per pose with its timestamp in seconds. The
        output is one point and one vertex per joint at every time step, with the point
        array JointName and the field data LengthUnit.
      </Documentation>
      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The joint table to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The timestamps of the poses, in seconds.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="tsv csv txt"
                       file_description="Joint Sequence Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
