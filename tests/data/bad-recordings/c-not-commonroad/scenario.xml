<?xml version="1.0"?>
<OpenSCENARIO>
</OpenSCENARIO>
