# filled in by the component
