# The replicas behind one ClusterIP; put an Ingress or a LoadBalancer in front of it.
apiVersion: v1
kind: Service
metadata:
  name: inkmesh
  labels:
    app.kubernetes.io/name: inkmesh
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: inkmesh
    app.kubernetes.io/component: api
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
